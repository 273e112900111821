#include <ink/core/log.hpp>
#include <ink/render/style_library.hpp>
#include <ink/scene/style_names.hpp>

namespace ink::render {
namespace {

// The plain pipeline a key falls back to: same pass, flags and targets, no style fields.
PipelineKey plain_fallback(PipelineKey key) {
    key.model = static_cast<std::uint8_t>(scene::ShadingModel::Plain);
    key.shades = 0;
    key.bands = 0;
    key.variant = 0;
    return key;
}

} // namespace

gpu::PipelineDesc scene_pipeline_base(const PipelineKey& key, const SceneTargets& targets) {
    gpu::PipelineDesc d;
    d.vertex_layout = gpu::VertexLayout::Mesh;
    d.vertex_shader = "mesh.vert.spv";
    d.cull = (key.flags & KEY_DOUBLE_SIDED) != 0 ? gpu::CullMode::None : gpu::CullMode::Back;
    d.front_face = (key.flags & KEY_FRONT_CLOCKWISE) != 0 ? gpu::FrontFace::Clockwise
                                                          : gpu::FrontFace::CounterClockwise;
    d.depth_test = true;
    const bool blend = (key.flags & KEY_ALPHA_BLEND) != 0;
    d.depth_write = !blend;
    d.depth_compare = gpu::CompareOp::LessOrEqual;
    d.color_count = 3;
    d.color_formats = {targets.color, targets.normal, targets.id, gpu::Format::Undefined};
    d.blend = {blend ? gpu::BlendMode::Alpha : gpu::BlendMode::Opaque, gpu::BlendMode::Opaque,
               gpu::BlendMode::Opaque, gpu::BlendMode::Opaque};
    d.depth_format = targets.depth;
    if ((key.flags & KEY_ALPHA_MASK) != 0) {
        d.spec_constants.push_back({SPEC_ALPHA_MASK, 1u});
    }
    return d;
}

void StyleLibrary::add(scene::ShadingModel model, std::unique_ptr<StyleProgram> program) {
    m_programs[static_cast<std::size_t>(model)] = std::move(program);
}

const StyleProgram* StyleLibrary::find(scene::ShadingModel model) const {
    const auto i = static_cast<std::size_t>(model);
    return i < m_programs.size() ? m_programs[i].get() : nullptr;
}

std::optional<scene::ShadingModel> StyleLibrary::model_named(std::string_view name) const {
    for (std::size_t i = 0; i < m_programs.size(); ++i) {
        if (m_programs[i] && m_programs[i]->name() == name) {
            return static_cast<scene::ShadingModel>(i);
        }
    }
    return std::nullopt;
}

std::vector<std::string> StyleLibrary::names() const {
    std::vector<std::string> out;
    for (const auto& p : m_programs) {
        if (p) {
            out.emplace_back(p->name());
        }
    }
    return out;
}

Result<gpu::PipelineId> StyleLibrary::pipeline(gpu::Device& device, const PipelineKey& key) {
    if (auto it = m_pipelines.find(key); it != m_pipelines.end()) {
        return it->second;
    }
    const StyleProgram* program = find(key.shading());
    if (program == nullptr) {
        const std::string_view name = scene::shading_model_name(key.shading());
        return error(
            ErrorKind::InvalidInput,
            "style '" + std::string(name) + "' is not built (no program registered" +
                (name == "hatch" || name == "combined" ? "; hatching is a later issue)" : ")"));
    }
    if (m_frozen) {
        // Never compile inside the frame: draw with the nearest prewarmed pipeline - the same
        // style with its default shades/bands, else plain - until the scene is prepared again.
        if (!m_warned) {
            log::warn("render",
                      "pipeline for style '{}' (shades {}, bands {}) was not prewarmed; "
                      "drawing with the nearest prewarmed one",
                      program->name(), key.shades, key.bands);
            m_warned = true;
        }
        PipelineKey near = key;
        near.shades = key.shades != 0 ? static_cast<std::uint8_t>(scene::DEFAULT_SHADES) : 0;
        near.bands = key.bands != 0 ? static_cast<std::uint8_t>(scene::DEFAULT_BANDS) : 0;
        if (auto it = m_pipelines.find(near); it != m_pipelines.end()) {
            return it->second;
        }
        if (auto it = m_pipelines.find(plain_fallback(key)); it != m_pipelines.end()) {
            return it->second;
        }
        return error(ErrorKind::Internal, "fallback pipeline missing (nothing was prewarmed)");
    }
    gpu::PipelineDesc desc = program->specialize(key, m_targets);
    auto id = device.create_pipeline(desc);
    if (!id) {
        return id.error();
    }
    m_pipelines.emplace(key, *id);
    return *id;
}

Result<void> StyleLibrary::prewarm(gpu::Device& device, std::span<const PipelineKey> keys) {
    const bool frozen = m_frozen;
    m_frozen = false;
    for (const PipelineKey& key : keys) {
        auto id = pipeline(device, key);
        if (!id) {
            m_frozen = frozen;
            return id.error();
        }
        // The fallback of every key exists too, so a late key can always draw.
        if (find(scene::ShadingModel::Plain) != nullptr) {
            auto fb = pipeline(device, plain_fallback(key));
            if (!fb) {
                m_frozen = frozen;
                return fb.error();
            }
        }
    }
    m_frozen = frozen;
    return {};
}

} // namespace ink::render
