#include <ink/core/log.hpp>
#include <ink/core/paths.hpp>
#include <ink/render/style_library.hpp>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <system_error>

namespace ink::render {
namespace {

// Parameters parsed straight onto an entity's components.
class EntityParams final : public StyleParams {
  public:
    EntityParams(ecs::World& world, ecs::Entity e) : m_world(world), m_entity(e) {}

  private:
    void* slot(const Ops& ops) override { return ops.on_entity(m_world, m_entity); }
    ecs::World& m_world;
    ecs::Entity m_entity;
};

} // namespace

StyleValue::StyleValue(const StyleValue& other) : StyleParams(other), m_id(other.m_id) {
    for (const auto& [ops, value] : other.m_params) {
        m_params.emplace_back(ops, ops->clone(value.get()));
    }
}

StyleValue& StyleValue::operator=(const StyleValue& other) {
    if (this != &other) {
        StyleValue copy(other);
        *this = std::move(copy);
    }
    return *this;
}

void StyleValue::apply(ecs::World& world, ecs::Entity e) const {
    world.emplace_or_replace<scene::Style>(e, scene::Style{m_id});
    for (const auto& [ops, value] : m_params) {
        ops->apply(world, e, value.get());
    }
}

void* StyleValue::slot(const Ops& ops) {
    for (auto& [o, value] : m_params) {
        if (o == &ops) {
            return value.get();
        }
    }
    m_params.emplace_back(&ops, ops.make());
    return m_params.back().second.get();
}

std::uint8_t surface_varyings(const PipelineKey& key, std::uint8_t style_reads) {
    std::uint8_t v = style_reads & VARYINGS_ALL;
    if (key.lights == LIGHTS_ANY) {
        v |= VARYING_WORLD | VARYING_DRAW; // the loop's count, any light type
    } else {
        // Specular needs the view direction, other lights than suns their distance.
        const std::uint32_t types = layout_light_types(key.lights);
        bool world = layout_has_specular(key.lights);
        for (std::uint32_t i = 0; i < layout_light_count(key.lights); ++i) {
            const std::uint32_t type = (types >> (2u * i)) & 3u;
            world = world || type != static_cast<std::uint32_t>(scene::LightType::Directional);
        }
        if (world) {
            v |= VARYING_WORLD;
        }
    }
    if (has_geometry(key.targets)) {
        v |= VARYING_WORLD | VARYING_DRAW; // view depth, id
    }
    if ((key.flags & KEY_TEXTURED) != 0) {
        v |= VARYING_UV;
    }
    if ((key.flags & KEY_EMISSIVE) != 0) {
        v |= VARYING_EMISSIVE;
    }
    return v;
}

std::string surface_shader(std::string_view source, std::uint8_t varyings) {
    varyings &= VARYINGS_ALL;
    return varyings == VARYINGS_ALL ? fmt::format("{}.spv", source)
                                    : fmt::format("{}.v{}.spv", source, varyings);
}

gpu::PipelineDesc scene_pipeline_base(const PipelineKey& key, const SceneTargets& targets,
                                      std::uint8_t varyings) {
    gpu::PipelineDesc d;
    // Without v_uv, mesh.vert reads no uv either: lavapipe fetches every attribute declared.
    d.vertex_layout = (varyings & VARYING_UV) != 0 ? gpu::VertexLayout::MeshSurface
                                                   : gpu::VertexLayout::MeshPositionNormal;
    d.vertex_shader = surface_shader("mesh.vert", varyings);
    d.cull = (key.flags & KEY_DOUBLE_SIDED) != 0 ? gpu::CullMode::None : gpu::CullMode::Back;
    d.front_face = (key.flags & KEY_FRONT_CLOCKWISE) != 0 ? gpu::FrontFace::Clockwise
                                                          : gpu::FrontFace::CounterClockwise;
    d.depth_test = true;
    const bool blend = (key.flags & KEY_ALPHA_BLEND) != 0;
    d.depth_write = !blend;
    d.depth_compare = gpu::CompareOp::LessOrEqual;
    // Colour is location 0 and the geometry target 1 in every shader, written only when the key
    // says so (normal and id come together: the renderer plans them so).
    const bool normal = (key.targets & TARGET_NORMAL) != 0;
    const bool id = (key.targets & TARGET_ID) != 0;
    d.color_count = has_geometry(key.targets) ? 2 : 1;
    d.color_formats = {targets.color,
                       has_geometry(key.targets) ? targets.geometry : gpu::Format::Undefined,
                       gpu::Format::Undefined, gpu::Format::Undefined};
    d.blend = {blend ? gpu::BlendMode::Alpha : gpu::BlendMode::Opaque, gpu::BlendMode::Opaque,
               gpu::BlendMode::Opaque, gpu::BlendMode::Opaque};
    d.depth_format = targets.depth;
    if ((key.flags & KEY_ALPHA_MASK) != 0) {
        d.spec_constants.push_back({SPEC_ALPHA_MASK, 1u});
    }
    if (normal) {
        d.spec_constants.push_back({SPEC_WRITE_NORMAL, 1u});
    }
    if (id) {
        d.spec_constants.push_back({SPEC_WRITE_ID, 1u});
    }
    if ((key.flags & KEY_TEXTURED) != 0) {
        d.spec_constants.push_back({SPEC_TEXTURED, 1u});
    }
    if ((key.flags & KEY_UNLIT) != 0) {
        d.spec_constants.push_back({SPEC_UNLIT, 1u});
    }
    if ((key.flags & KEY_EMISSIVE) != 0) {
        d.spec_constants.push_back({SPEC_EMISSIVE, 1u});
    }
    if (key.lights != LIGHTS_ANY) {
        d.spec_constants.push_back({SPEC_LIGHT_COUNT, layout_light_count(key.lights)});
        d.spec_constants.push_back({SPEC_LIGHT_TYPES, layout_light_types(key.lights)});
        d.spec_constants.push_back({SPEC_LIGHT_SPECULAR, layout_specular_lights(key.lights)});
        d.spec_constants.push_back({SPEC_LIGHT_RANGED, layout_has_range(key.lights) ? 1u : 0u});
    }
    return d;
}

void encode_base_per_vertex(const PipelineKey& key, gpu::PipelineDesc& desc) {
    if ((key.flags & KEY_TEXTURED) == 0) {
        desc.spec_constants.push_back({SPEC_BASE_ENCODED, 1u});
    }
}

bool style_fits_alpha(const PipelineKey& key) {
    return (key.flags & (KEY_ALPHA_BLEND | KEY_ALPHA_MASK)) == 0;
}

Result<scene::StyleId> StyleLibrary::add(std::unique_ptr<StyleProgram> program) {
    INK_CHECK(program != nullptr, "StyleLibrary::add: null program");
    const std::string name(program->name());
    if (name.empty()) {
        return error(ErrorKind::InvalidInput, "a style needs a name");
    }
    if (id_named(name)) {
        return error(ErrorKind::InvalidInput, "style '" + name + "' is registered twice");
    }
    if (m_programs.size() >= MAX_STYLES) {
        return error(ErrorKind::InvalidInput, "too many styles (at most 255)");
    }
    m_programs.push_back(std::move(program));
    return static_cast<scene::StyleId>(m_programs.size() - 1);
}

const StyleProgram* StyleLibrary::find(scene::StyleId id) const {
    return id < m_programs.size() ? m_programs[id].get() : nullptr;
}

std::optional<scene::StyleId> StyleLibrary::id_named(std::string_view name) const {
    for (std::size_t i = 0; i < m_programs.size(); ++i) {
        if (m_programs[i]->name() == name) {
            return static_cast<scene::StyleId>(i);
        }
    }
    return std::nullopt;
}

std::string_view StyleLibrary::name_of(scene::StyleId id) const {
    const StyleProgram* p = find(id);
    return p != nullptr ? p->name() : std::string_view{};
}

std::vector<std::string> StyleLibrary::names() const {
    std::vector<std::string> out;
    for (const auto& p : m_programs) {
        out.emplace_back(p->name());
    }
    return out;
}

std::string StyleLibrary::name_list(std::string_view separator) const {
    std::string out;
    for (const auto& p : m_programs) {
        out += (out.empty() ? "" : std::string(separator)) + std::string(p->name());
    }
    return out.empty() ? "none registered" : out;
}

Result<StyleValue> StyleLibrary::parse(JsonReader& in, std::string_view style_key,
                                       std::optional<scene::StyleId> fallback) const {
    INK_TRY(in.expect_object());
    // "preset": a shipped preset (assets/styles/NAME.json) is the starting point; the object's
    // own keys override it.
    std::optional<StyleValue> base;
    std::string preset;
    auto has_preset = in.read("preset", preset);
    if (!has_preset) {
        return has_preset.error();
    }
    if (*has_preset) {
        const bool plain_name =
            !preset.empty() &&
            preset.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-_") == std::string::npos;
        if (!plain_name) {
            return in.fail("preset", "must be a preset name (lower case letters, digits, - and "
                                     "_), got \"" +
                                         preset + "\"");
        }
        const std::filesystem::path path = style_preset_path(preset);
        if (std::error_code ec; !std::filesystem::is_regular_file(path, ec)) {
            return in.fail("preset", fmt::format("no preset \"{}\" (shipped: {})", preset,
                                                 fmt::join(style_preset_names(), ", ")));
        }
        auto loaded = load_preset(path);
        if (!loaded) {
            return loaded.error();
        }
        base = std::move(*loaded);
        fallback = base->id();
    }
    std::optional<scene::StyleId> id = fallback;
    std::string name;
    auto named = in.read(style_key, name);
    if (!named) {
        return named.error();
    }
    if (*named) {
        id = id_named(name);
        if (!id) {
            return in.fail(style_key,
                           fmt::format("unknown style \"{}\" (registered: {})", name, name_list()));
        }
    }
    if (!id) {
        return in.fail(style_key, "missing (one of " + name_list() + ")");
    }
    const StyleProgram* program = find(*id);
    if (program == nullptr) {
        return error(ErrorKind::InvalidInput,
                     in.file() + ": no style is registered (the application adds style plugins)");
    }
    StyleValue value = base ? std::move(*base) : StyleValue(*id);
    value.set_id(*id);
    INK_TRY(program->parse(in, value));
    return value;
}

Result<void> StyleLibrary::parse_onto(JsonReader& in, scene::StyleId style, ecs::World& world,
                                      ecs::Entity e) const {
    INK_TRY(in.expect_object());
    const StyleProgram* program = find(style);
    INK_CHECK(program != nullptr, "parse_onto: unregistered style");
    EntityParams params(world, e);
    return program->parse(in, params);
}

Result<StyleValue> StyleLibrary::parse_preset(std::string_view json_text, std::string_view source,
                                              std::vector<std::string>* warnings) const {
    nlohmann::json root;
    try {
        // nlohmann reports syntax errors by exception; load-time code, never per frame.
        root = nlohmann::json::parse(json_text.begin(), json_text.end());
    } catch (const nlohmann::json::parse_error& e) {
        std::string what = e.what();
        if (auto p = what.find("] "); what.rfind("[json.exception", 0) == 0 && p != what.npos) {
            what = what.substr(p + 2); // drop nlohmann's "[json.exception.parse_error.101]"
        }
        return error(ErrorKind::InvalidInput, fmt::format("{}: not valid JSON: {}", source, what));
    }
    std::vector<std::string> unknown;
    JsonReader in(root, std::string(source), "", &unknown);
    INK_TRY(in.expect_object());
    if (in.has("model") && !in.has("style")) {
        return in.fail("model", "is called \"style\" now");
    }
    if (in.has("preset")) {
        return in.fail("preset", "a preset cannot start from another preset");
    }
    std::string text;
    for (const char* key : {"name", "description"}) {
        if (auto r = in.read(key, text); !r) {
            return r.error();
        }
    }
    auto value = parse(in, "style", std::nullopt);
    if (!value) {
        return value.error();
    }
    in.warn_unread();
    for (std::string& w : unknown) {
        log::warn("styles", "{}", w);
        if (warnings != nullptr) {
            warnings->push_back(std::move(w));
        }
    }
    return value;
}

Result<StyleValue> StyleLibrary::load_preset(const std::filesystem::path& path,
                                             std::vector<std::string>* warnings) const {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        return error(ErrorKind::NotFound, fmt::format("{}: no such preset file", path.string()));
    }
    std::ifstream file(path, std::ios::binary);
    if (!file.is_open()) {
        return error(ErrorKind::Io, fmt::format("{}: cannot open the file", path.string()));
    }
    std::ostringstream text;
    text << file.rdbuf();
    if (file.bad()) {
        return error(ErrorKind::Io, fmt::format("{}: cannot read the file", path.string()));
    }
    return parse_preset(text.str(), path.string(), warnings);
}

PipelineKey StyleLibrary::any_lights_fallback(PipelineKey key) {
    key.lights = LIGHTS_ANY;
    return key;
}

PipelineKey StyleLibrary::near_fallback(PipelineKey key) const {
    if (const StyleProgram* p = find(key.style)) {
        key.style_bits = p->default_bits();
    }
    return key;
}

PipelineKey StyleLibrary::default_fallback(PipelineKey key) const {
    key.style = scene::DEFAULT_STYLE;
    const StyleProgram* p = find(scene::DEFAULT_STYLE);
    key.style_bits = p != nullptr ? p->default_bits() : 0;
    return key;
}

Result<gpu::PipelineId> StyleLibrary::pipeline(gpu::Device& device, const PipelineKey& key) {
    if (auto it = m_pipelines.find(key); it != m_pipelines.end()) {
        return it->second;
    }
    const StyleProgram* program = find(key.style);
    if (program == nullptr) {
        return error(
            ErrorKind::InvalidInput,
            fmt::format("style id {} is not registered (registered: {})", key.style, name_list()));
    }
    if (m_frozen) {
        // Never compile inside the frame: draw with the nearest prewarmed pipeline until the
        // scene is prepared again.
        ++m_fallbacks;
        if (!m_warned) {
            log::warn("render",
                      "pipeline for style '{}' (bits {:#x}) was not prewarmed; drawing with the "
                      "nearest prewarmed one",
                      program->name(), key.style_bits);
            m_warned = true;
        }
        // The same look for any lights first (the light set changed since the prewarm), then
        // the style's defaults, then the default style.
        const PipelineKey generic = any_lights_fallback(key);
        for (const PipelineKey& k : {generic, near_fallback(key), default_fallback(key),
                                     near_fallback(generic), default_fallback(generic)}) {
            if (auto it = m_pipelines.find(k); it != m_pipelines.end()) {
                return it->second;
            }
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
    Result<void> result;
    for (const PipelineKey& key : keys) {
        // The fallbacks of every key exist too, so a late key can always draw, whatever lights.
        const PipelineKey wanted[] = {key, near_fallback(key), default_fallback(key),
                                      default_fallback(any_lights_fallback(key))};
        for (const PipelineKey& k : wanted) {
            if (&k != &wanted[0] && find(k.style) == nullptr) {
                continue; // no default style: nothing to fall back on
            }
            if (auto id = pipeline(device, k); !id) {
                result = id.error();
                break;
            }
        }
        if (!result) {
            break;
        }
    }
    m_frozen = frozen;
    return result;
}

std::filesystem::path style_preset_dir() {
    return asset_dir() / "styles";
}

std::filesystem::path style_preset_path(std::string_view name, const std::filesystem::path& dir) {
    return dir / (std::string(name) + ".json");
}

std::vector<std::string> style_preset_names(const std::filesystem::path& dir) {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
        if (entry.is_regular_file(ec) && entry.path().extension() == ".json") {
            names.push_back(entry.path().stem().string());
        }
    }
    std::sort(names.begin(), names.end());
    return names;
}

} // namespace ink::render
