#pragma once
// Image-space edges: after the composite, a full-screen pass that finds lines in the scene
// targets (depth + normal, or the colour image) and blends them into the output, for the
// objects whose Outline asks for edges only (masked through the id target).

#include <ink/render/render_pass.hpp>
#include <ink/styles/outline.hpp>

#include <utility>
#include <vector>

namespace ink::styles {

/// The "edges" pass (fullscreen.vert + edges.frag).
class EdgePass final : public render::RenderPass {
  public:
    [[nodiscard]] std::string_view name() const override { return "edges"; }
    /// The normal and id targets, and the colour for EdgeMethod::Colour.
    [[nodiscard]] render::TargetSet reads() const override;
    [[nodiscard]] render::TargetSet writes() const override;
    /// Runs when a visible object asks for edges; reads EdgeSettings from the world.
    bool prepare(const ecs::World* world, render::FrameScene& frame) override;
    Result<void> prewarm(render::PassPrewarm& ctx) override;
    Result<void> record(render::PassContext& ctx) override;

  private:
    Result<gpu::PipelineId> pipeline(gpu::Device& device, gpu::Format output, EdgeMethod method,
                                     int radius);

    std::vector<std::pair<std::uint32_t, gpu::PipelineId>> m_pipelines; ///< (format, method)
    EdgeSettings m_settings;
    int m_radius = 1; ///< this frame's tap radius in pixels (from the widest line)
};

} // namespace ink::styles
