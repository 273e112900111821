#pragma once
// The inverted hull: after the scene pass, the back faces of every object whose Outline asks for
// a hull, pushed out along the import-time outline normals (a constant width in pixels, or in
// world units), drawn in the outline colour into the scene targets (colour, normal and id when
// the frame has them, depth) like any object.

#include <ink/render/render_pass.hpp>

#include <array>
#include <vector>

namespace ink::styles {

/// The "hull" pass (hull.vert + hull.frag).
class HullPass final : public render::RenderPass {
  public:
    [[nodiscard]] std::string_view name() const override { return "hull"; }
    /// Loads colour and depth (it draws over the scene and is hidden by what stands in front).
    [[nodiscard]] render::TargetSet reads() const override;
    [[nodiscard]] render::TargetSet writes() const override;
    /// Runs when a visible object asks for a hull.
    bool prepare(const ecs::World* world, render::FrameScene& frame) override;
    Result<void> resolve(render::FrameScene& frame, render::StyleLibrary& styles,
                         gpu::Device& device) override;
    Result<void> prewarm(render::PassPrewarm& ctx) override;
    Result<void> record(render::PassContext& ctx) override;

  private:
    // One pipeline per scene-target layout (TargetBits 0..3) and winding (mirrored objects).
    static std::size_t slot(std::uint8_t targets, bool clockwise) {
        return std::size_t{targets} * 2 + (clockwise ? 1 : 0);
    }
    Result<gpu::PipelineId> pipeline(gpu::Device& device, const render::StyleLibrary& styles,
                                     std::uint8_t targets, bool clockwise, bool compile);

    std::array<gpu::PipelineId, 8> m_pipelines{};
    std::vector<std::size_t> m_draws; ///< indices into the frame's draw items, in draw order
    std::array<gpu::PipelineId, 2> m_frame_pipelines{}; ///< this frame's: counter-clockwise, cw
};

} // namespace ink::styles
