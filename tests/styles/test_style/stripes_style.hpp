#pragma once
// test-stripes: a style that lives only in the tests, registered through the public plugin API
// like any application's own style: its params component, parser, key bits, per-object data and
// shader (test_stripes.frag). Nothing under framework/ or styles/ knows it.

#include <ink/app/app.hpp>
#include <ink/render/style_program.hpp>

#include <glm/glm.hpp>

#include <atomic>
#include <cstdint>

namespace ink::test {

/// The style's parameter component.
struct StripeParams {
    std::uint8_t stripes = 4;          ///< bands over the object's height (key bits)
    glm::vec3 color{0.1f, 0.3f, 0.9f}; ///< every other band (style data)
};

/// Horizontal bands; key bits = the band count.
class StripesStyle final : public render::StyleProgram {
  public:
    [[nodiscard]] std::string_view name() const override { return "test-stripes"; }
    Result<void> parse(JsonReader& in, render::StyleParams& out) const override;
    [[nodiscard]] std::uint32_t key_bits(const ecs::World& world, ecs::Entity e) const override;
    [[nodiscard]] std::uint32_t default_bits() const override { return StripeParams{}.stripes; }
    void write_object(const ecs::World& world, ecs::Entity e,
                      render::StyleData& out) const override;
    [[nodiscard]] gpu::PipelineDesc specialize(const render::PipelineKey& key,
                                               const render::SceneTargets& targets) const override;

    /// Key bits of every specialize() call so far, as a bit set of band counts (test probe).
    static std::atomic<std::uint64_t> specialized;
};

/// The plugin: `app.add_plugin(test::StripesPlugin{})`.
struct StripesPlugin {
    void build(app::App& app);
};

} // namespace ink::test
