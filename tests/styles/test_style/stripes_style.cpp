#include "stripes_style.hpp"

#include <ink/core/check.hpp>

namespace ink::test {

std::atomic<std::uint64_t> StripesStyle::specialized{0};

Result<void> StripesStyle::parse(JsonReader& in, render::StyleParams& out) const {
    StripeParams& p = out.get<StripeParams>();
    INK_TRY(in.read("stripes", p.stripes, 2, 32));
    INK_TRY(in.read("stripe_color", p.color, Range{0.0, 1.0}));
    return {};
}

std::uint32_t StripesStyle::key_bits(const ecs::World& world, ecs::Entity e) const {
    const StripeParams* p = world.try_get<StripeParams>(e);
    return p != nullptr ? p->stripes : default_bits();
}

void StripesStyle::write_object(const ecs::World& world, ecs::Entity e,
                                render::StyleData& out) const {
    const StripeParams* p = world.try_get<StripeParams>(e);
    out[0] = glm::vec4(p != nullptr ? p->color : StripeParams{}.color, 1.0f);
}

gpu::PipelineDesc StripesStyle::specialize(const render::PipelineKey& key,
                                           const render::SceneTargets& targets) const {
    specialized.fetch_or(std::uint64_t{1} << (key.style_bits & 63u));
    gpu::PipelineDesc d = render::scene_pipeline_base(key, targets);
    d.name = "test-stripes";
    d.fragment_shader = "test_stripes.frag.spv";
    d.spec_constants.push_back({0, key.style_bits});
    return d;
}

void StripesPlugin::build(app::App& app) {
    auto id = app.add_style(std::make_unique<StripesStyle>());
    INK_CHECK(id.ok(), "test-stripes registered twice");
}

} // namespace ink::test
