#include "builtin_passes.hpp"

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
    auto scene = std::make_unique<ScenePass>();
    m_scene_pass = scene.get();
    m_passes.push_back(std::move(scene));
    auto composite = std::make_unique<CompositePass>();
    m_composite_pass = composite.get();
    m_passes.push_back(std::move(composite));
    auto hud = std::make_unique<HudOverlayPass>();
    m_hud_pass = hud.get();
    m_passes.push_back(std::move(hud));
    m_pass_timestamps.assign(m_passes.size(), UINT32_MAX);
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
    for (const FrameTexture& t : m_frame_textures) {
        if (t.image.valid()) {
            m_device.destroy(t.image);
        }
    }
    for (MaterialInfo& m : m_materials) {
        m_device.destroy(m.set);
    }
    for (FrameBuffers& f : m_frames) {
        if (f.uniforms.valid()) {
            m_device.destroy(f.uniforms);
        }
        destroy_object_buffers(f);
    }
    for (gpu::ImageId i : {m_targets.color, m_targets.geometry, m_targets.depth}) {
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

void Renderer::set_frame_texture(std::uint32_t slot, gpu::ImageId image, gpu::SamplerId sampler) {
    INK_CHECK(slot < FRAME_TEXTURES, "set_frame_texture: slot out of range");
    FrameTexture& t = m_frame_textures[slot];
    if (t.image.valid() && t.image != image) {
        m_device.destroy(t.image); // deferred: frames in flight may still sample it
    }
    t = {image, sampler};
}

gpu::ImageId Renderer::frame_texture(std::uint32_t slot) const {
    INK_CHECK(slot < FRAME_TEXTURES, "frame_texture: slot out of range");
    return m_frame_textures[slot].image;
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

Result<void> Renderer::ensure_targets(gpu::Extent extent, std::uint8_t scene_targets, bool color) {
    if (m_targets.extent != extent) {
        for (gpu::ImageId* i : {&m_targets.color, &m_targets.geometry, &m_targets.depth}) {
            if (i->valid()) {
                m_device.destroy(*i); // deferred: the previous frame may still read them
                *i = {};
            }
        }
        m_targets.extent = extent;
    }
    const SceneTargets& f = m_styles.targets();
    const std::uint32_t color_usage =
        gpu::IMAGE_COLOR_ATTACHMENT | gpu::IMAGE_SAMPLED | gpu::IMAGE_TRANSFER_SRC;
    // The geometry target exists only once a frame writes it.
    const struct {
        gpu::ImageId* image;
        gpu::Format format;
        std::uint32_t usage;
        const char* name;
        bool wanted;
    } wanted[] = {
        {&m_targets.color, f.color, color_usage, "scene colour", color},
        {&m_targets.geometry, f.geometry, color_usage, "scene geometry",
         has_geometry(scene_targets)},
        {&m_targets.depth, f.depth, gpu::IMAGE_DEPTH_ATTACHMENT | gpu::IMAGE_SAMPLED, "scene depth",
         true},
    };
    for (const auto& w : wanted) {
        if (!w.wanted || w.image->valid()) {
            continue;
        }
        auto image =
            m_device.create_image({extent.width, extent.height, 1, 1, w.format, w.usage, w.name});
        if (!image) {
            return error(ErrorKind::Gpu, std::string("cannot create the ") + w.name + " target");
        }
        *w.image = *image;
    }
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
    destroy_object_buffers(frame);
    const std::uint64_t capacity = std::max<std::uint64_t>(64, count + count / 2);
    // Where the device's uniform offset alignment divides sizeof(ObjectData) (lavapipe: 16), the
    // storage buffer's array is also the per-draw uniform blocks; elsewhere they are a copy.
    const bool shared = object_stride() == sizeof(ObjectData);
    auto sb = m_device.create_buffer({capacity * sizeof(ObjectData),
                                      gpu::BUFFER_STORAGE | (shared ? gpu::BUFFER_UNIFORM : 0u),
                                      gpu::MemoryUsage::Upload, "objects"});
    if (!sb) {
        return sb.error();
    }
    frame.objects = *sb;
    frame.object_uniforms = *sb;
    if (!shared) {
        auto ub = m_device.create_buffer({capacity * object_stride(), gpu::BUFFER_UNIFORM,
                                          gpu::MemoryUsage::Upload, "object uniforms"});
        if (!ub) {
            return ub.error();
        }
        frame.object_uniforms = *ub;
    }
    const gpu::SetWrite write =
        gpu::SetWrite::of_buffer(0, frame.object_uniforms, 0, sizeof(ObjectData));
    auto set = m_device.create_set(gpu::SET_OBJECT, std::span(&write, 1));
    if (!set) {
        return set.error();
    }
    frame.object_set = *set;
    frame.object_capacity = capacity;
    return {};
}

void Renderer::destroy_object_buffers(FrameBuffers& frame) {
    if (!frame.objects.valid()) {
        return;
    }
    if (frame.object_uniforms != frame.objects) {
        m_device.destroy(frame.object_uniforms);
    }
    m_device.destroy(frame.objects);
    m_device.destroy(frame.object_set);
    frame.objects = {};
    frame.object_uniforms = {};
    frame.object_set = {};
    frame.object_capacity = 0;
}

std::uint32_t Renderer::object_stride() const {
    const std::uint32_t align = std::max<std::uint32_t>(1, m_device.uniform_offset_alignment());
    return (static_cast<std::uint32_t>(sizeof(ObjectData)) + align - 1) / align * align;
}

std::size_t Renderer::scene_index() const {
    for (std::size_t i = 0; i < m_passes.size(); ++i) {
        if (m_passes[i].get() == m_scene_pass) {
            return i;
        }
    }
    return 0;
}

void Renderer::add_pass(std::unique_ptr<RenderPass> pass, std::string_view before) {
    INK_CHECK(pass != nullptr, "add_pass: null pass");
    for (const auto& p : m_passes) {
        INK_CHECK(p->name() != pass->name(), "add_pass: a pass of that name exists");
    }
    auto at = std::find_if(m_passes.begin(), m_passes.end(),
                           [&](const auto& p) { return p->name() == before; });
    INK_CHECK(at != m_passes.end(), "add_pass: no pass named 'before'");
    INK_CHECK(at - m_passes.begin() > static_cast<std::ptrdiff_t>(scene_index()),
              "add_pass: passes go after the scene pass");
    m_passes.insert(at, std::move(pass));
    m_pass_timestamps.assign(m_passes.size(), UINT32_MAX);
}

std::vector<std::string> Renderer::pass_names() const {
    std::vector<std::string> out;
    for (const auto& p : m_passes) {
        out.emplace_back(p->name());
    }
    return out;
}

namespace {

std::uint8_t scene_bits_read(TargetSet reads) {
    std::uint8_t bits = 0;
    if ((reads & target_bit(Target::Normal)) != 0) {
        bits |= TARGET_NORMAL;
    }
    if ((reads & target_bit(Target::Id)) != 0) {
        bits |= TARGET_ID;
    }
    return geometry_layout(bits);
}

} // namespace

std::vector<std::uint8_t> Renderer::scene_target_layouts() const {
    std::vector<std::uint8_t> out = {0};
    std::uint8_t all = 0; // the union is a layout too: every such pass running at once
    for (std::size_t i = scene_index() + 1; i < m_passes.size(); ++i) {
        const std::uint8_t bits = scene_bits_read(m_passes[i]->reads());
        all |= bits;
        if (std::find(out.begin(), out.end(), bits) == out.end()) {
            out.push_back(bits);
        }
    }
    if (std::find(out.begin(), out.end(), all) == out.end()) {
        out.push_back(all);
    }
    return out;
}

Result<void> Renderer::prepare(gpu::Format output) {
    for (std::size_t s = 0; s < m_styles.size(); ++s) {
        INK_TRY(m_styles.find(static_cast<scene::StyleId>(s))->prepare_gpu(*this));
    }
    INK_TRY(m_device.flush_uploads());
    m_output_format = output;
    PassPrewarm ctx{m_device, m_styles, output};
    for (const auto& pass : m_passes) {
        INK_TRY(pass->prewarm(ctx));
    }
    return {};
}

Result<void> Renderer::plan_frame(FrameScene& frame, const ecs::World* world) {
    FramePlan& plan = frame.plan;
    plan.valid = false;
    plan.active.assign(m_passes.size(), false);
    TargetSet read_later = 0;
    const std::size_t scene = scene_index();
    for (std::size_t i = 0; i < m_passes.size(); ++i) {
        const bool active = m_passes[i]->prepare(world, frame);
        plan.active[i] = active;
        if (active && i > scene) {
            read_later |= m_passes[i]->reads();
        }
    }
    plan.scene_targets = geometry_layout(
        static_cast<std::uint8_t>(scene_bits_read(read_later) | frame.extra_targets));
    plan.depth_read = (read_later & target_bit(Target::Depth)) != 0;
    // When only the composite reads the scene colour and the output has its format, the scene
    // pass draws straight into the output and the composite (a full-screen copy) is skipped.
    TargetSet color_readers = 0;
    std::size_t composite = m_passes.size();
    for (std::size_t i = scene + 1; i < m_passes.size(); ++i) {
        if (m_passes[i].get() == m_composite_pass) {
            composite = i;
        } else if (plan.active[i]) {
            color_readers |= m_passes[i]->reads() & target_bit(Target::Color);
        }
    }
    plan.direct_output = composite < m_passes.size() && color_readers == 0 &&
                         m_output_format == m_styles.targets().color;
    if (plan.direct_output) {
        plan.active[composite] = false;
    }
    for (DrawItem& item : frame.draws.items) {
        item.key.targets = plan.scene_targets;
        auto pipeline = m_styles.pipeline(m_device, item.key);
        if (!pipeline) {
            return pipeline.error();
        }
        item.pipeline = *pipeline;
    }
    for (std::size_t i = 0; i < m_passes.size(); ++i) {
        if (plan.active[i]) {
            INK_TRY(m_passes[i]->resolve(frame, m_styles, m_device));
        }
    }
    plan.valid = true;
    return {};
}

void Renderer::set_overlay(OverlayFn overlay) {
    m_hud_pass->set_overlay(std::move(overlay));
}

const gpu::CommandStats& Renderer::scene_stats() const {
    return m_scene_pass->stats();
}

Result<void> Renderer::record(gpu::CommandList& cmd, const FrameScene& frame, gpu::ImageId output) {
    if (frame.error) {
        return *frame.error;
    }
    INK_CHECK(frame.plan.valid && frame.plan.active.size() == m_passes.size(),
              "Renderer::record: the frame was not planned (Renderer::plan_frame)");
    const gpu::Extent extent = m_device.image_extent(output);
    const bool direct = frame.plan.direct_output;
    INK_CHECK(!direct || m_device.image_format(output) == m_styles.targets().color,
              "Renderer::record: the frame was planned for another output format");
    INK_TRY(ensure_targets(extent, frame.plan.scene_targets, !direct));
    m_frame_targets = m_targets;
    if (direct) {
        m_frame_targets.color = output;
    }
    FrameBuffers& buffers = m_frames[m_device.frame_slot()];
    INK_TRY(ensure_object_capacity(buffers, frame.draws.objects.size()));

    FrameUniforms u;
    u.view = frame.view.view;
    u.proj = frame.view.proj;
    u.view_proj = frame.view.proj * frame.view.view;
    u.camera_pos = glm::vec4(frame.view.position, 1.0f);
    u.viewport = {static_cast<float>(extent.width), static_cast<float>(extent.height),
                  1.0f / static_cast<float>(extent.width),
                  1.0f / static_cast<float>(extent.height)};
    const auto light_count = std::min<std::size_t>(frame.lights.size(), MAX_LIGHTS);
    u.params = {frame.time, frame.shininess, static_cast<float>(light_count), 0.0f};
    for (std::size_t i = 0; i < light_count; ++i) {
        u.lights[i] = frame.lights[i];
        u.lights[i].direction = unit_light_direction(frame.lights[i].direction);
    }
    std::memcpy(m_device.mapped(buffers.uniforms), &u, sizeof(u));
    if (!frame.draws.objects.empty()) {
        std::memcpy(m_device.mapped(buffers.objects), frame.draws.objects.data(),
                    frame.draws.objects.size() * sizeof(ObjectData));
        if (buffers.object_uniforms != buffers.objects) {
            auto* uniforms = static_cast<std::byte*>(m_device.mapped(buffers.object_uniforms));
            const std::uint32_t stride = object_stride();
            for (std::size_t i = 0; i < frame.draws.objects.size(); ++i) {
                std::memcpy(uniforms + i * stride, &frame.draws.objects[i], sizeof(ObjectData));
            }
        }
    }

    std::array<gpu::SetWrite, 2 + FRAME_TEXTURES> frame_set;
    std::size_t writes = 0;
    frame_set[writes++] = gpu::SetWrite::of_buffer(0, buffers.uniforms, 0, sizeof(FrameUniforms));
    frame_set[writes++] = gpu::SetWrite::of_buffer(1, buffers.objects);
    for (std::uint32_t i = 0; i < FRAME_TEXTURES; ++i) {
        if (m_frame_textures[i].image.valid()) {
            frame_set[writes++] = gpu::SetWrite::of_image(
                FRAME_TEXTURE_BINDING + i, m_frame_textures[i].image, m_frame_textures[i].sampler);
        }
    }
    PassContext ctx{cmd,
                    m_device,
                    *this,
                    frame,
                    m_frame_targets,
                    output,
                    m_device.image_format(output),
                    extent,
                    std::span<const gpu::SetWrite>(frame_set.data(), writes),
                    buffers.object_set,
                    object_stride()};
    std::fill(m_pass_timestamps.begin(), m_pass_timestamps.end(), UINT32_MAX);
    for (std::size_t i = 0; i < m_passes.size(); ++i) {
        if (!frame.plan.active[i]) {
            continue;
        }
        const std::uint32_t begin = cmd.write_timestamp();
        INK_TRY(m_passes[i]->record(ctx));
        cmd.write_timestamp();
        m_pass_timestamps[i] = begin;
    }
    return {};
}

} // namespace ink::render
