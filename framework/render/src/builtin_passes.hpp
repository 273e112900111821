#pragma once
// The passes every frame has: scene (objects into colour + depth, and the normal and id targets
// when a later pass reads them), composite (scene colour into the output) and HUD (the overlay).

#include <ink/render/renderer.hpp>

#include <utility>
#include <vector>

namespace ink::render {

/// Draws the frame's draw list with the pipelines render_prepare resolved.
class ScenePass final : public RenderPass {
  public:
    [[nodiscard]] std::string_view name() const override { return "scene"; }
    [[nodiscard]] TargetSet reads() const override { return 0; }
    [[nodiscard]] TargetSet writes() const override {
        return target_bit(Target::Color) | target_bit(Target::Normal) | target_bit(Target::Id) |
               target_bit(Target::Depth);
    }
    Result<void> record(PassContext& ctx) override;
    /// Counters of the last recorded scene pass.
    [[nodiscard]] const gpu::CommandStats& stats() const { return m_stats; }

  private:
    gpu::CommandStats m_stats;
};

/// Copies the display-referred scene colour into the output image.
class CompositePass final : public RenderPass {
  public:
    [[nodiscard]] std::string_view name() const override { return "composite"; }
    [[nodiscard]] TargetSet reads() const override { return target_bit(Target::Color); }
    [[nodiscard]] TargetSet writes() const override { return target_bit(Target::Output); }
    Result<void> prewarm(PassPrewarm& ctx) override;
    Result<void> record(PassContext& ctx) override;

  private:
    Result<gpu::PipelineId> pipeline(gpu::Device& device, gpu::Format output);
    std::vector<std::pair<gpu::Format, gpu::PipelineId>> m_pipelines;
};

/// The overlay (HUD) over the output; runs only when an overlay is set.
class HudOverlayPass final : public RenderPass {
  public:
    [[nodiscard]] std::string_view name() const override { return "hud"; }
    [[nodiscard]] TargetSet reads() const override { return target_bit(Target::Output); }
    [[nodiscard]] TargetSet writes() const override { return target_bit(Target::Output); }
    bool prepare(const ecs::World* /*world*/, FrameScene& /*frame*/) override {
        return static_cast<bool>(m_overlay);
    }
    Result<void> record(PassContext& ctx) override;
    void set_overlay(OverlayFn overlay) { m_overlay = std::move(overlay); }

  private:
    OverlayFn m_overlay;
};

} // namespace ink::render
