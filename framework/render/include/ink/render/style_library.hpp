#pragma once
// The style registry: each shading model has a StyleProgram that turns a PipelineKey into a
// PipelineDesc; the library memoises key -> PipelineId on a Device.

#include <ink/gpu/device.hpp>
#include <ink/render/pipeline_key.hpp>
#include <ink/scene/components.hpp>

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace ink::render {

/// Attachment formats of the scene pass (every shading model writes all of them).
struct SceneTargets {
    gpu::Format color = gpu::Format::RGBA8Unorm;   ///< display-referred colour
    gpu::Format normal = gpu::Format::RGBA16Float; ///< view-space normal + view depth
    gpu::Format id = gpu::Format::R32Uint;         ///< object id
    gpu::Format depth = gpu::Format::D32Float;
};

/// One shading model: names it and describes its pipelines. Pure (no GPU calls).
class StyleProgram {
  public:
    virtual ~StyleProgram() = default;
    /// The style's name as users write it ("plain", "cel-hsl").
    [[nodiscard]] virtual std::string_view name() const = 0;
    /// The pipeline for a key whose model is this style's.
    [[nodiscard]] virtual gpu::PipelineDesc specialize(const PipelineKey& key,
                                                       const SceneTargets& targets) const = 0;
};

/// Specialisation constant id of surface.glsl's ALPHA_MASK (alpha-tested materials).
inline constexpr std::uint32_t SPEC_ALPHA_MASK = 10;

/// Fills the parts every scene-pass pipeline shares (vertex layout, cull from the key's flags,
/// depth, the four targets, the alpha-mask constant); styles then set their shaders and
/// constants.
gpu::PipelineDesc scene_pipeline_base(const PipelineKey& key, const SceneTargets& targets);

/// Registered styles and the pipelines made for them.
class StyleLibrary {
  public:
    /// Registers (or replaces) the program of a shading model.
    void add(scene::ShadingModel model, std::unique_ptr<StyleProgram> program);
    /// The program of a model, or nullptr.
    [[nodiscard]] const StyleProgram* find(scene::ShadingModel model) const;
    /// The model whose program has this name.
    [[nodiscard]] std::optional<scene::ShadingModel> model_named(std::string_view name) const;
    /// Names of all registered styles, in model order.
    [[nodiscard]] std::vector<std::string> names() const;

    /// The pipeline for a key; created on first use. Creation after freeze() logs once and
    /// returns the fallback (plain) pipeline, so a frame never waits on a compile.
    Result<gpu::PipelineId> pipeline(gpu::Device& device, const PipelineKey& key);
    /// Creates pipelines for every key in `keys` (scene load).
    Result<void> prewarm(gpu::Device& device, std::span<const PipelineKey> keys);
    /// From now on a missing pipeline is not compiled in the frame (see pipeline()).
    void freeze() { m_frozen = true; }
    /// Scene target formats the pipelines are made for.
    void set_targets(const SceneTargets& targets) { m_targets = targets; }
    [[nodiscard]] const SceneTargets& targets() const { return m_targets; }

  private:
    std::array<std::unique_ptr<StyleProgram>, scene::SHADING_MODEL_COUNT> m_programs;
    std::unordered_map<PipelineKey, gpu::PipelineId, PipelineKeyHash> m_pipelines;
    SceneTargets m_targets;
    bool m_frozen = false;
    bool m_warned = false;
};

} // namespace ink::render
