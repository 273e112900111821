#include <ink/core/check.hpp>
#include <ink/core/log.hpp>
#include <ink/render/renderer.hpp>

#include <algorithm>
#include <cstring>

namespace ink::render {
namespace {

gpu::SamplerDesc to_sampler(const scene::SamplerData& s) {
    auto wrap = [](scene::SamplerData::Wrap w) {
        switch (w) {
        case scene::SamplerData::Wrap::ClampToEdge:
            return gpu::SamplerDesc::Wrap::ClampToEdge;
        case scene::SamplerData::Wrap::MirroredRepeat:
            return gpu::SamplerDesc::Wrap::MirroredRepeat;
        case scene::SamplerData::Wrap::Repeat:
            break;
        }
        return gpu::SamplerDesc::Wrap::Repeat;
    };
    auto filter = [](scene::SamplerData::Filter f) {
        return f == scene::SamplerData::Filter::Nearest ? gpu::SamplerDesc::Filter::Nearest
                                                        : gpu::SamplerDesc::Filter::Linear;
    };
    gpu::SamplerDesc d;
    d.mag = filter(s.mag);
    d.min = filter(s.min);
    d.mip = s.mipmaps ? gpu::SamplerDesc::Filter::Linear : gpu::SamplerDesc::Filter::Nearest;
    d.wrap_u = wrap(s.wrap_u);
    d.wrap_v = wrap(s.wrap_v);
    // Anisotropic filtering blends neighbouring texels, which a Nearest sampler must not do.
    const bool linear =
        s.min == scene::SamplerData::Filter::Linear && s.mag == scene::SamplerData::Filter::Linear;
    d.max_anisotropy = linear ? 4.0f : 1.0f;
    return d;
}

} // namespace

Renderer::Renderer(gpu::Device& device, StyleLibrary& styles) : m_device(device), m_styles(styles) {
    auto material = add_material(scene::MaterialData{});
    INK_CHECK(material.ok(), "cannot create the default material");
    m_default_material = *material;
    auto sampler = m_device.create_sampler(
        {gpu::SamplerDesc::Filter::Nearest, gpu::SamplerDesc::Filter::Nearest,
         gpu::SamplerDesc::Filter::Nearest, gpu::SamplerDesc::Wrap::ClampToEdge,
         gpu::SamplerDesc::Wrap::ClampToEdge, 1.0f});
    INK_CHECK(sampler.ok(), "cannot create the point sampler");
    m_point_sampler = *sampler;
    m_pass_timestamps.fill(UINT32_MAX);
}

Renderer::~Renderer() {
    m_device.wait_idle();
    for (MeshInfo& m : m_meshes) {
        m_device.destroy(m.vertices);
        m_device.destroy(m.indices);
    }
    for (gpu::ImageId t : m_textures) {
        m_device.destroy(t);
    }
    for (MaterialInfo& m : m_materials) {
        m_device.destroy(m.set);
    }
    for (FrameBuffers& f : m_frames) {
        if (f.uniforms.valid()) {
            m_device.destroy(f.uniforms);
        }
        if (f.objects.valid()) {
            m_device.destroy(f.objects);
        }
    }
    for (gpu::ImageId i : {m_targets.color, m_targets.normal, m_targets.id, m_targets.depth}) {
        if (i.valid()) {
            m_device.destroy(i);
        }
    }
}

Result<MeshHandle> Renderer::add_mesh(const scene::MeshData& mesh) {
    if (mesh.vertices.empty() || mesh.indices.empty()) {
        return error(ErrorKind::InvalidInput, "mesh '" + mesh.name + "' has no triangles");
    }
    MeshInfo info;
    const auto vbytes = std::as_bytes(std::span(mesh.vertices));
    const auto ibytes = std::as_bytes(std::span(mesh.indices));
    auto vb = m_device.create_buffer(
        {vbytes.size(), gpu::BUFFER_VERTEX, gpu::MemoryUsage::GpuOnly, mesh.name + " vertices"});
    if (!vb) {
        return vb.error();
    }
    auto ib = m_device.create_buffer(
        {ibytes.size(), gpu::BUFFER_INDEX, gpu::MemoryUsage::GpuOnly, mesh.name + " indices"});
    if (!ib) {
        m_device.destroy(*vb);
        return ib.error();
    }
    INK_TRY(m_device.write_buffer(*vb, vbytes));
    INK_TRY(m_device.write_buffer(*ib, ibytes));
    info.vertices = *vb;
    info.indices = *ib;
    info.index_count = static_cast<std::uint32_t>(mesh.indices.size());
    info.bounds_min = mesh.bounds_min;
    info.bounds_max = mesh.bounds_max;
    info.has_uv = mesh.has_uv;
    m_meshes.push_back(info);
    return MeshHandle{static_cast<std::uint32_t>(m_meshes.size() - 1), 1};
}

Result<TextureHandle> Renderer::add_texture(const scene::ImageData& image, bool srgb,
                                            const scene::SamplerData& sampler) {
    if (image.width == 0 || image.height == 0 ||
        image.rgba.size() != std::size_t{image.width} * image.height * 4) {
        return error(ErrorKind::InvalidInput, "image '" + image.name + "' has no valid pixels");
    }
    auto id = m_device.create_image({image.width, image.height, 1, sampler.mipmaps ? 0u : 1u,
                                     srgb ? gpu::Format::RGBA8Srgb : gpu::Format::RGBA8Unorm,
                                     gpu::IMAGE_SAMPLED, image.name});
    if (!id) {
        return id.error();
    }
    INK_TRY(m_device.write_image(*id, std::as_bytes(std::span(image.rgba)), 0, 0, sampler.mipmaps));
    auto s = m_device.create_sampler(to_sampler(sampler));
    if (!s) {
        return s.error();
    }
    m_textures.push_back(*id);
    m_texture_samplers.push_back(*s);
    return TextureHandle{static_cast<std::uint32_t>(m_textures.size() - 1), 1};
}

Result<MaterialHandle> Renderer::add_material(const scene::MaterialData& material,
                                              TextureHandle base_color) {
    MaterialInfo info;
    info.data = material;
    std::vector<gpu::SetWrite> writes;
    if (base_color.valid()) {
        INK_CHECK(base_color.index < m_textures.size(), "invalid TextureHandle");
        writes.push_back(gpu::SetWrite::of_image(0, m_textures[base_color.index],
                                                 m_texture_samplers[base_color.index]));
        info.has_texture = true;
    }
    auto set = m_device.create_set(gpu::SET_MATERIAL, writes);
    if (!set) {
        return set.error();
    }
    info.set = *set;
    m_materials.push_back(std::move(info));
    return MaterialHandle{static_cast<std::uint32_t>(m_materials.size() - 1), 1};
}

Result<void> Renderer::finish_uploads() {
    return m_device.flush_uploads();
}

const MeshInfo& Renderer::mesh(MeshHandle handle) const {
    INK_CHECK(handle.index < m_meshes.size(), "invalid MeshHandle");
    return m_meshes[handle.index];
}

const MaterialInfo& Renderer::material(MaterialHandle handle) const {
    INK_CHECK(handle.index < m_materials.size(), "invalid MaterialHandle");
    return m_materials[handle.index];
}

Result<void> Renderer::ensure_targets(gpu::Extent extent) {
    if (m_targets.extent == extent && m_targets.color.valid()) {
        return {};
    }
    for (gpu::ImageId i : {m_targets.color, m_targets.normal, m_targets.id, m_targets.depth}) {
        if (i.valid()) {
            m_device.destroy(i); // deferred: the previous frame may still read them
        }
    }
    const SceneTargets& f = m_styles.targets();
    const std::uint32_t color_usage =
        gpu::IMAGE_COLOR_ATTACHMENT | gpu::IMAGE_SAMPLED | gpu::IMAGE_TRANSFER_SRC;
    auto make = [&](gpu::Format format, std::uint32_t usage, const char* name) {
        return m_device.create_image({extent.width, extent.height, 1, 1, format, usage, name});
    };
    auto color = make(f.color, color_usage, "scene colour");
    auto normal = make(f.normal, color_usage, "scene normal");
    auto id = make(f.id, color_usage, "scene id");
    auto depth = make(f.depth, gpu::IMAGE_DEPTH_ATTACHMENT | gpu::IMAGE_SAMPLED, "scene depth");
    if (!color || !normal || !id || !depth) {
        return error(ErrorKind::Gpu, "cannot create the scene render targets");
    }
    m_targets = {*color, *normal, *id, *depth, extent};
    return {};
}

Result<void> Renderer::ensure_object_capacity(FrameBuffers& frame, std::size_t count) {
    if (!frame.uniforms.valid()) {
        auto ub = m_device.create_buffer({sizeof(FrameUniforms), gpu::BUFFER_UNIFORM,
                                          gpu::MemoryUsage::Upload, "frame uniforms"});
        if (!ub) {
            return ub.error();
        }
        frame.uniforms = *ub;
    }
    count = std::max<std::size_t>(count, 1);
    if (frame.object_capacity >= count) {
        return {};
    }
    if (frame.objects.valid()) {
        m_device.destroy(frame.objects);
    }
    const std::uint64_t capacity = std::max<std::uint64_t>(64, count + count / 2);
    auto sb = m_device.create_buffer(
        {capacity * sizeof(ObjectData), gpu::BUFFER_STORAGE, gpu::MemoryUsage::Upload, "objects"});
    if (!sb) {
        return sb.error();
    }
    frame.objects = *sb;
    frame.object_capacity = capacity;
    return {};
}

Result<void> Renderer::prepare(gpu::Format output) {
    auto composite = composite_pipeline(output);
    if (!composite) {
        return composite.error();
    }
    return {};
}

Result<gpu::PipelineId> Renderer::composite_pipeline(gpu::Format output) {
    for (const auto& [format, id] : m_composite) {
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
    auto id = m_device.create_pipeline(d);
    if (!id) {
        return id.error();
    }
    m_composite.emplace_back(output, *id);
    return *id;
}

Result<void> Renderer::record(gpu::CommandList& cmd, const FrameInput& input, gpu::ImageId output) {
    INK_CHECK(input.draws != nullptr, "FrameInput without a draw list");
    const gpu::Extent extent = m_device.image_extent(output);
    INK_TRY(ensure_targets(extent));
    FrameBuffers& frame = m_frames[m_device.frame_slot()];
    INK_TRY(ensure_object_capacity(frame, input.draws->objects.size()));

    FrameUniforms u;
    u.view = input.view.view;
    u.proj = input.view.proj;
    u.view_proj = input.view.proj * input.view.view;
    u.camera_pos = glm::vec4(input.view.position, 1.0f);
    u.viewport = {static_cast<float>(extent.width), static_cast<float>(extent.height),
                  1.0f / static_cast<float>(extent.width),
                  1.0f / static_cast<float>(extent.height)};
    const auto light_count = std::min<std::size_t>(input.lights.size(), MAX_LIGHTS);
    u.params = {input.time, input.shininess, static_cast<float>(light_count), 0.0f};
    std::copy_n(input.lights.begin(), light_count, u.lights);
    std::memcpy(m_device.mapped(frame.uniforms), &u, sizeof(u));
    if (!input.draws->objects.empty()) {
        std::memcpy(m_device.mapped(frame.objects), input.draws->objects.data(),
                    input.draws->objects.size() * sizeof(ObjectData));
    }

    m_pass_timestamps.fill(UINT32_MAX);
    const glm::vec4& clear = input.clear_color;
    // Scene pass: every style writes colour, normal, id and depth.
    m_pass_timestamps[0] = cmd.write_timestamp();
    gpu::PassDesc scene;
    scene.name = "scene";
    scene.colors[0] = {m_targets.color, gpu::LoadOp::Clear, {clear.r, clear.g, clear.b, clear.a}};
    scene.colors[1] = {m_targets.normal, gpu::LoadOp::Clear, {0.0f, 0.0f, 0.0f, 0.0f}};
    scene.colors[2] = {m_targets.id, gpu::LoadOp::Clear};
    scene.color_count = 3;
    scene.depth = {m_targets.depth, gpu::LoadOp::Clear};
    const gpu::CommandStats before = cmd.stats();
    cmd.begin_pass(scene);
    const gpu::SetWrite frame_writes[] = {
        gpu::SetWrite::of_buffer(0, frame.uniforms, 0, sizeof(FrameUniforms)),
        gpu::SetWrite::of_buffer(1, frame.objects)};
    cmd.bind_transient_set(gpu::SET_FRAME, frame_writes);
    MaterialHandle bound_material{UINT32_MAX, 0};
    MeshHandle bound_mesh{UINT32_MAX, 0};
    for (const DrawItem& item : input.draws->items) {
        auto pipeline = m_styles.pipeline(m_device, item.key);
        if (!pipeline) {
            cmd.end_pass();
            return pipeline.error();
        }
        cmd.bind_pipeline(*pipeline);
        if (item.material != bound_material) {
            cmd.bind_set(gpu::SET_MATERIAL, material(item.material).set);
            bound_material = item.material;
        }
        const MeshInfo& m = mesh(item.mesh);
        if (item.mesh != bound_mesh) {
            cmd.bind_vertex_buffer(m.vertices);
            cmd.bind_index_buffer(m.indices, gpu::IndexType::U32);
            bound_mesh = item.mesh;
        }
        cmd.draw_indexed(m.index_count, 1, 0, 0, item.object);
    }
    cmd.end_pass();
    m_scene_stats = cmd.stats() - before;
    cmd.write_timestamp();

    // Composite into the output (swapchain image or offscreen target).
    m_pass_timestamps[1] = cmd.write_timestamp();
    auto composite = composite_pipeline(m_device.image_format(output));
    if (!composite) {
        return composite.error();
    }
    const gpu::ImageId reads[] = {m_targets.color};
    gpu::PassDesc pass;
    pass.name = "composite";
    pass.colors[0] = {output, gpu::LoadOp::DontCare};
    pass.color_count = 1;
    pass.reads = reads;
    cmd.begin_pass(pass);
    cmd.bind_pipeline(*composite);
    const gpu::SetWrite pass_writes[] = {
        gpu::SetWrite::of_image(0, m_targets.color, m_point_sampler)};
    cmd.bind_transient_set(gpu::SET_PASS, pass_writes);
    cmd.draw(3);
    cmd.end_pass();
    cmd.write_timestamp();

    if (m_overlay) {
        m_pass_timestamps[2] = cmd.write_timestamp();
        gpu::PassDesc hud;
        hud.name = "hud";
        hud.colors[0] = {output, gpu::LoadOp::Load};
        hud.color_count = 1;
        cmd.begin_pass(hud);
        m_overlay(cmd, extent, m_device.image_format(output));
        cmd.end_pass();
        cmd.write_timestamp();
    }
    return {};
}

} // namespace ink::render
