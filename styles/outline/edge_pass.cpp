#include "outline/edge_pass.hpp"

#include <ink/render/renderer.hpp>

#include <algorithm>
#include <cmath>
#include <span>

namespace ink::styles {
namespace {

using render::Target;
using render::target_bit;

// edges.frag's push constants.
struct EdgeConstants {
    float depth_threshold;
    float cos_crease;
    float colour_threshold;
    std::int32_t radius;
    float max_width;
};

// Taps at distance d give a pixel coverage h + 1 - d for a line of half-width h (edges.frag),
// so they matter out to d < h + 1.
int tap_radius(float width) {
    const float half = 0.5f * std::min(width, MAX_EDGE_WIDTH);
    return std::max(1, static_cast<int>(std::ceil(half + 1.0f)) - 1);
}

} // namespace

render::TargetSet EdgePass::reads() const {
    // Only Sobel samples the colour: depth + normal edges leave the renderer free to draw the
    // scene straight into the output (FramePlan::direct_output), which they then draw over.
    const render::TargetSet color =
        m_settings.method == EdgeMethod::Colour ? target_bit(Target::Color) : 0;
    return color | target_bit(Target::Normal) | target_bit(Target::Id);
}

render::TargetSet EdgePass::writes() const {
    return target_bit(Target::Output);
}

EdgePass::~EdgePass() {
    if (m_device == nullptr) {
        return;
    }
    for (std::size_t i = 0; i < m_tables.size(); ++i) {
        if (m_tables[i].valid()) {
            m_device->destroy(m_table_sets[i]);
            m_device->destroy(m_tables[i]);
        }
    }
}

bool EdgePass::prepare(const ecs::World* world, render::FrameScene& frame) {
    const EdgeSettings* settings = world != nullptr ? world->try_resource<EdgeSettings>() : nullptr;
    m_settings = settings != nullptr ? *settings : EdgeSettings{};
    m_radius = 1;
    m_looks.clear();
    for (render::ObjectData& o : frame.draws.objects) {
        if ((o.ids.w & render::OUTLINE_EDGES) == 0) {
            o.ids.w = render::with_id_tag(o.ids.w, 0);
            continue;
        }
        const bool world_units = (o.ids.w & render::OUTLINE_WORLD) != 0;
        // A width in world units is known in pixels only per pixel: take the widest.
        m_radius = std::max(m_radius, tap_radius(world_units ? MAX_EDGE_WIDTH : o.outline.w));
        // The edge pass reads the look from the id target's tag, not from objects[]: on
        // lavapipe a storage-buffer read per pixel and neighbour cost it a tenth of its frame.
        const glm::vec4 look(glm::vec3(o.outline), world_units ? -o.outline.w : o.outline.w);
        auto it = std::find(m_looks.begin(), m_looks.end(), look);
        if (it == m_looks.end() && m_looks.size() < MAX_EDGE_LOOKS) {
            it = m_looks.insert(m_looks.end(), look);
        } else if (it == m_looks.end()) {
            it = m_looks.end() - 1;
        }
        const auto tag = static_cast<std::uint32_t>(it - m_looks.begin()) + 1;
        o.ids.w = render::with_id_tag(o.ids.w, tag);
    }
    return !m_looks.empty();
}

Result<gpu::DescriptorSetId> EdgePass::upload_looks(gpu::Device& device) {
    INK_CHECK(m_device == nullptr || m_device == &device, "EdgePass: one device only");
    m_device = &device;
    const std::uint32_t slot = device.frame_slot();
    constexpr std::uint64_t bytes = (MAX_EDGE_LOOKS + 1) * sizeof(glm::vec4);
    if (!m_tables[slot].valid()) {
        auto buffer = device.create_buffer(
            {bytes, gpu::BUFFER_UNIFORM, gpu::MemoryUsage::Upload, "edge looks"});
        if (!buffer) {
            return buffer.error();
        }
        const gpu::SetWrite write = gpu::SetWrite::of_buffer(0, *buffer, 0, bytes);
        auto set = device.create_set(gpu::SET_OBJECT, std::span(&write, 1));
        if (!set) {
            device.destroy(*buffer);
            return set.error();
        }
        m_tables[slot] = *buffer;
        m_table_sets[slot] = *set;
    }
    // Entry 0 is tag 0 (no edges), never read.
    auto* table = static_cast<glm::vec4*>(device.mapped(m_tables[slot]));
    table[0] = glm::vec4(0.0f);
    std::copy(m_looks.begin(), m_looks.end(), table + 1);
    return m_table_sets[slot];
}

Result<gpu::PipelineId> EdgePass::pipeline(gpu::Device& device, gpu::Format output,
                                           EdgeMethod method, int radius) {
    // Lines up to 2 px look at the 4 neighbours only (edges.frag WIDE = 0); Sobel's tap spacing
    // is its own, so it has one pipeline.
    const std::uint32_t wide = method == EdgeMethod::DepthNormal && radius > 1 ? 1u : 0u;
    const std::uint32_t key =
        static_cast<std::uint32_t>(output) << 8 | static_cast<std::uint32_t>(method) << 1 | wide;
    for (const auto& [k, id] : m_pipelines) {
        if (k == key) {
            return id;
        }
    }
    gpu::PipelineDesc d;
    d.name = "outline edges";
    d.vertex_shader = "edges.vert.spv";
    d.fragment_shader = "edges.frag.spv";
    d.vertex_layout = gpu::VertexLayout::None;
    d.cull = gpu::CullMode::None;
    d.depth_test = false;
    d.depth_write = false;
    d.color_formats[0] = output;
    d.blend[0] = gpu::BlendMode::Alpha;
    d.spec_constants = {
        {0, gpu::is_srgb(output) ? 1u : 0u}, {1, static_cast<std::uint32_t>(method)}, {2, wide}};
    auto id = device.create_pipeline(d);
    if (!id) {
        return id.error();
    }
    m_pipelines.emplace_back(key, *id);
    return *id;
}

Result<void> EdgePass::prewarm(render::PassPrewarm& ctx) {
    const std::pair<EdgeMethod, int> kinds[] = {
        {EdgeMethod::DepthNormal, 1}, {EdgeMethod::DepthNormal, 2}, {EdgeMethod::Colour, 1}};
    for (const auto& [method, radius] : kinds) {
        if (auto id = pipeline(ctx.device, ctx.output_format, method, radius); !id) {
            return id.error();
        }
    }
    return {};
}

Result<void> EdgePass::record(render::PassContext& ctx) {
    // Prewarmed for the presenter's format; another output (a hand-built frame) compiles here,
    // once, as the composite does.
    auto edges = pipeline(ctx.device, ctx.output_format, m_settings.method, m_radius);
    if (!edges) {
        return edges.error();
    }
    // Without Sobel the colour is not read (and may be the output itself): binding 0 keeps the
    // device's stand-in texture.
    const bool colour = m_settings.method == EdgeMethod::Colour;
    const gpu::ImageId reads_all[] = {ctx.targets.geometry, ctx.targets.color};
    const std::span<const gpu::ImageId> reads(reads_all, colour ? 2 : 1);
    gpu::PassDesc pass;
    pass.name = "edges";
    pass.colors[0] = {ctx.output, gpu::LoadOp::Load};
    pass.color_count = 1;
    pass.reads = reads;
    gpu::CommandList& cmd = ctx.cmd;
    cmd.begin_pass(pass);
    cmd.bind_pipeline(*edges);
    ctx.bind_frame_set();
    const gpu::SamplerId point = ctx.renderer.point_sampler();
    const gpu::SetWrite writes[] = {gpu::SetWrite::of_image(1, ctx.targets.geometry, point),
                                    gpu::SetWrite::of_image(0, ctx.targets.color, point)};
    cmd.bind_transient_set(gpu::SET_PASS, std::span(writes, colour ? 2 : 1));
    auto looks = upload_looks(ctx.device);
    if (!looks) {
        return looks.error();
    }
    cmd.bind_set(gpu::SET_OBJECT, *looks);
    const EdgeConstants constants{
        m_settings.depth_threshold,
        std::cos(glm::radians(std::clamp(m_settings.crease_degrees, 0.0f, 180.0f))),
        m_settings.colour_threshold, m_radius, MAX_EDGE_WIDTH};
    cmd.push_constants(&constants, sizeof(constants));
    cmd.draw(3);
    cmd.end_pass();
    return {};
}

} // namespace ink::styles
