#include "outline/hull_pass.hpp"

#include <ink/render/renderer.hpp>
#include <ink/render/style_library.hpp>

#include <algorithm>

namespace ink::styles {
namespace {

using render::Target;
using render::target_bit;

// Every layout plan_frame() can choose (normal and id share the geometry target).
constexpr std::uint8_t LAYOUTS[] = {0, render::TARGET_GEOMETRY};

} // namespace

render::TargetSet HullPass::reads() const {
    // The colour is drawn over (loaded as an attachment), never sampled: the scene may draw
    // straight into the output (FramePlan::direct_output) and the hull after it, which saves
    // the composite's full-screen copy.
    return target_bit(Target::Depth);
}

render::TargetSet HullPass::writes() const {
    return target_bit(Target::Color) | target_bit(Target::Normal) | target_bit(Target::Id) |
           target_bit(Target::Depth);
}

Result<gpu::PipelineId> HullPass::pipeline(gpu::Device& device, const render::StyleLibrary& styles,
                                           std::uint8_t targets, bool clockwise, bool compile) {
    gpu::PipelineId& id = m_pipelines[slot(targets, clockwise)];
    if (id.valid()) {
        return id;
    }
    if (!compile) {
        return error(ErrorKind::Internal,
                     "hull pipeline was not prewarmed (call Renderer::prepare at load)");
    }
    render::PipelineKey key;
    key.pass = static_cast<std::uint8_t>(render::PassKind::OutlineHull);
    key.targets = targets;
    key.flags = clockwise ? render::KEY_FRONT_CLOCKWISE : 0;
    // The scene's attachments, depth state and target-write constants, with the hull's shaders:
    // front faces culled, so only the pushed-out back faces show, around the object.
    gpu::PipelineDesc d = render::scene_pipeline_base(key, styles.targets());
    d.name = "outline hull";
    d.vertex_layout = gpu::VertexLayout::Mesh; // the hull reads the outline normals
    d.vertex_shader = "hull.vert.spv";
    d.fragment_shader = "hull.frag.spv";
    d.cull = gpu::CullMode::Front;
    auto created = device.create_pipeline(d);
    if (!created) {
        return created.error();
    }
    id = *created;
    return id;
}

Result<void> HullPass::prewarm(render::PassPrewarm& ctx) {
    for (const std::uint8_t targets : LAYOUTS) {
        for (const bool clockwise : {false, true}) {
            if (auto p = pipeline(ctx.device, ctx.styles, targets, clockwise, true); !p) {
                return p.error();
            }
        }
    }
    return {};
}

bool HullPass::prepare(const ecs::World* /*world*/, render::FrameScene& frame) {
    m_draws.clear();
    const render::DrawList& list = frame.draws;
    for (std::size_t i = 0; i < list.items.size(); ++i) {
        if ((list.objects[list.items[i].object].ids.w & render::OUTLINE_HULL) != 0) {
            m_draws.push_back(i);
        }
    }
    // One bind per winding, then one per mesh.
    std::stable_sort(m_draws.begin(), m_draws.end(), [&](std::size_t a, std::size_t b) {
        const render::DrawItem& x = list.items[a];
        const render::DrawItem& y = list.items[b];
        const bool xcw = (x.key.flags & render::KEY_FRONT_CLOCKWISE) != 0;
        const bool ycw = (y.key.flags & render::KEY_FRONT_CLOCKWISE) != 0;
        return xcw != ycw ? ycw : x.mesh < y.mesh;
    });
    return !m_draws.empty();
}

Result<void> HullPass::resolve(render::FrameScene& frame, render::StyleLibrary& styles,
                               gpu::Device& device) {
    for (const bool clockwise : {false, true}) {
        // Never compiled once the library is frozen: the frame would wait on it.
        auto p = pipeline(device, styles, frame.plan.scene_targets, clockwise, !styles.frozen());
        if (!p) {
            return p.error();
        }
        m_frame_pipelines[clockwise ? 1 : 0] = *p;
    }
    return {};
}

Result<void> HullPass::record(render::PassContext& ctx) {
    const render::FrameScene& frame = ctx.frame;
    const std::uint8_t targets = frame.plan.scene_targets;
    gpu::PassDesc pass;
    pass.name = "hull";
    pass.colors[0] = {ctx.targets.color, gpu::LoadOp::Load};
    pass.color_count = 1;
    if (render::has_geometry(targets)) {
        pass.colors[1] = {ctx.targets.geometry, gpu::LoadOp::Load};
        pass.color_count = 2;
    }
    pass.depth = {ctx.targets.depth, gpu::LoadOp::Load};
    gpu::CommandList& cmd = ctx.cmd;
    cmd.begin_pass(pass);
    ctx.bind_frame_set();
    MeshHandle bound_mesh{UINT32_MAX, 0};
    for (const std::size_t i : m_draws) {
        const render::DrawItem& item = frame.draws.items[i];
        const bool clockwise = (item.key.flags & render::KEY_FRONT_CLOCKWISE) != 0;
        cmd.bind_pipeline(m_frame_pipelines[clockwise ? 1 : 0]);
        const render::MeshInfo& m = ctx.renderer.mesh(item.mesh);
        if (item.mesh != bound_mesh) {
            cmd.bind_vertex_buffer(m.vertices);
            cmd.bind_index_buffer(m.indices, gpu::IndexType::U32);
            bound_mesh = item.mesh;
        }
        cmd.draw_indexed(m.index_count, 1, 0, 0, item.object);
    }
    cmd.end_pass();
    return {};
}

} // namespace ink::styles
