#pragma once
// Image-space edges: after the composite, a full-screen pass that finds lines in the scene
// targets (depth + normal, or the colour image) and blends them into the output, for the
// objects whose Outline asks for edges only (masked through the id target).

#include <ink/render/render_pass.hpp>
#include <ink/styles/outline.hpp>

#include <glm/glm.hpp>

#include <array>
#include <utility>
#include <vector>

namespace ink::styles {

/// Most line looks (colour, width, unit) one frame's edges tell apart; objects past them draw
/// with the last one. A look is an object's id-target tag (render::ID_TAG_BITS).
inline constexpr std::size_t MAX_EDGE_LOOKS = render::ID_TAG_MAX;
static_assert(MAX_EDGE_LOOKS + 1 == 1024, "edges.frag's EdgeLooks holds tag 0 and every look");

/// The "edges" pass (edges.vert + edges.frag).
class EdgePass final : public render::RenderPass {
  public:
    EdgePass() = default;
    EdgePass(const EdgePass&) = delete;
    EdgePass& operator=(const EdgePass&) = delete;
    ~EdgePass() override;

    [[nodiscard]] std::string_view name() const override { return "edges"; }
    /// The normal and id targets, and the colour for EdgeMethod::Colour.
    [[nodiscard]] render::TargetSet reads() const override;
    [[nodiscard]] render::TargetSet writes() const override;
    /// Runs when a visible object asks for edges; reads EdgeSettings from the world and tags
    /// each object that asks for edges with its line look (render::with_id_tag).
    bool prepare(const ecs::World* world, render::FrameScene& frame) override;
    Result<void> prewarm(render::PassPrewarm& ctx) override;
    Result<void> record(render::PassContext& ctx) override;

    /// This frame's line looks, by tag - 1: rgb display-referred colour, w width (negative:
    /// world units).
    [[nodiscard]] const std::vector<glm::vec4>& looks() const { return m_looks; }

  private:
    Result<gpu::PipelineId> pipeline(gpu::Device& device, gpu::Format output, EdgeMethod method,
                                     int radius);
    /// The looks table of this frame slot, bound at SET_OBJECT (edges.frag's EdgeLooks).
    Result<gpu::DescriptorSetId> upload_looks(gpu::Device& device);

    std::vector<std::pair<std::uint32_t, gpu::PipelineId>> m_pipelines; ///< (format, method)
    EdgeSettings m_settings;
    int m_radius = 1; ///< this frame's tap radius in pixels (from the widest line)
    std::vector<glm::vec4> m_looks;
    gpu::Device* m_device = nullptr; ///< owner of the tables (set at the first record)
    std::array<gpu::BufferId, gpu::FRAMES_IN_FLIGHT> m_tables{};
    std::array<gpu::DescriptorSetId, gpu::FRAMES_IN_FLIGHT> m_table_sets{};
};

} // namespace ink::styles
