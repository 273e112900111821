#include "builtin_passes.hpp"

namespace ink::render {

Result<void> ScenePass::record(PassContext& ctx) {
    const FrameScene& frame = ctx.frame;
    const glm::vec4& clear = frame.clear_color;
    const std::uint8_t targets = frame.plan.scene_targets;
    gpu::PassDesc pass;
    pass.name = "scene";
    pass.colors[0] = {ctx.targets.color, gpu::LoadOp::Clear, {clear.r, clear.g, clear.b, clear.a}};
    pass.color_count = 1;
    if (has_geometry(targets)) {
        pass.colors[1] = {ctx.targets.geometry, gpu::LoadOp::Clear}; // zero: the background
        pass.color_count = 2;
    }
    pass.depth = {ctx.targets.depth, gpu::LoadOp::Clear};
    pass.depth.store = frame.plan.depth_read;
    gpu::CommandList& cmd = ctx.cmd;
    const gpu::CommandStats before = cmd.stats();
    cmd.begin_pass(pass);
    ctx.bind_frame_set();
    MaterialHandle bound_material{UINT32_MAX, 0};
    MeshHandle bound_mesh{UINT32_MAX, 0};
    for (const DrawItem& item : frame.draws.items) {
        cmd.bind_pipeline(item.pipeline);
        if (item.material != bound_material) {
            cmd.bind_set(gpu::SET_MATERIAL, ctx.renderer.material(item.material).set);
            bound_material = item.material;
        }
        const MeshInfo& m = ctx.renderer.mesh(item.mesh);
        if (item.mesh != bound_mesh) {
            cmd.bind_vertex_buffer(m.vertices);
            cmd.bind_index_buffer(m.indices, gpu::IndexType::U32);
            bound_mesh = item.mesh;
        }
        ctx.bind_object(item.object);
        const DrawConstants constants =
            draw_constants(frame.draws.objects[item.object], item.object);
        cmd.push_constants(&constants, sizeof(constants));
        cmd.draw_indexed(m.index_count, 1, 0, 0, item.object);
    }
    cmd.end_pass();
    m_stats = cmd.stats() - before;
    return {};
}

Result<gpu::PipelineId> CompositePass::pipeline(gpu::Device& device, gpu::Format output) {
    for (const auto& [format, id] : m_pipelines) {
        if (format == output) {
            return id;
        }
    }
    gpu::PipelineDesc d;
    d.name = "composite";
    d.vertex_shader = "fullscreen.vert.spv";
    d.fragment_shader = "composite.frag.spv";
    d.vertex_layout = gpu::VertexLayout::None;
    d.cull = gpu::CullMode::None;
    d.depth_test = false;
    d.depth_write = false;
    d.color_formats[0] = output;
    d.spec_constants = {{0, gpu::is_srgb(output) ? 1u : 0u}};
    auto id = device.create_pipeline(d);
    if (!id) {
        return id.error();
    }
    m_pipelines.emplace_back(output, *id);
    return *id;
}

Result<void> CompositePass::prewarm(PassPrewarm& ctx) {
    auto id = pipeline(ctx.device, ctx.output_format);
    if (!id) {
        return id.error();
    }
    return {};
}

Result<void> CompositePass::record(PassContext& ctx) {
    // An output format nobody prepared (a hand-built frame) is compiled here, once.
    auto composite = pipeline(ctx.device, ctx.output_format);
    if (!composite) {
        return composite.error();
    }
    const gpu::ImageId reads[] = {ctx.targets.color};
    gpu::PassDesc pass;
    pass.name = "composite";
    pass.colors[0] = {ctx.output, gpu::LoadOp::DontCare};
    pass.color_count = 1;
    pass.reads = reads;
    ctx.cmd.begin_pass(pass);
    ctx.cmd.bind_pipeline(*composite);
    const gpu::SetWrite writes[] = {
        gpu::SetWrite::of_image(0, ctx.targets.color, ctx.renderer.point_sampler())};
    ctx.cmd.bind_transient_set(gpu::SET_PASS, writes);
    ctx.cmd.draw(3);
    ctx.cmd.end_pass();
    return {};
}

Result<void> HudOverlayPass::record(PassContext& ctx) {
    gpu::PassDesc pass;
    pass.name = "hud";
    pass.colors[0] = {ctx.output, gpu::LoadOp::Load};
    pass.color_count = 1;
    ctx.cmd.begin_pass(pass);
    m_overlay(ctx.cmd, ctx.extent, ctx.output_format);
    ctx.cmd.end_pass();
    return {};
}

} // namespace ink::render
