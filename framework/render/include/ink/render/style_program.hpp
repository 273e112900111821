#pragma once
// A style is a plugin: a StyleProgram owns its name, its parameter component(s), how they are
// parsed from JSON (level files, glTF node extras, presets: one parser), the 32 key bits it
// packs from them, its per-object GPU data and its pipelines. The framework knows no style by
// name; applications register the ones they use (StyleLibrary::add).

#include <ink/core/json_reader.hpp>
#include <ink/core/result.hpp>
#include <ink/ecs/world.hpp>
#include <ink/gpu/pipeline_desc.hpp>
#include <ink/render/gpu_types.hpp>
#include <ink/render/pipeline_key.hpp>
#include <ink/scene/components.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ink::render {

class Renderer;

/// Attachment formats of the scene pass.
struct SceneTargets {
    gpu::Format color = gpu::Format::RGBA8Unorm; ///< display-referred colour
    /// View normal, view depth and id in one texel (render::GeometryTexel): one attachment
    /// to write and one fetch per tap for a pass that reads them.
    gpu::Format geometry = gpu::Format::RG32Uint;
    gpu::Format depth = gpu::Format::D32Float;
};

/// Where a style's parser puts the values it reads: one instance per parameter component type.
class StyleParams {
  public:
    virtual ~StyleParams() = default;
    /// The parameter component T being filled: the entity's own when parsing onto an entity
    /// (StyleLibrary::parse_onto), else a default-constructed T that apply() will copy.
    template <class T>
    T& get() {
        return *static_cast<T*>(slot(ops<T>()));
    }

  protected:
    // Type-erased operations on one parameter component type.
    struct Ops {
        std::shared_ptr<void> (*make)();
        std::shared_ptr<void> (*clone)(const void*);
        void (*apply)(ecs::World&, ecs::Entity, const void*);
        void* (*on_entity)(ecs::World&, ecs::Entity); // emplaced when absent, marked changed
    };
    template <class T>
    static const Ops& ops() {
        static const Ops o{[] { return std::shared_ptr<void>(std::make_shared<T>()); },
                           [](const void* v) {
                               return std::shared_ptr<void>(
                                   std::make_shared<T>(*static_cast<const T*>(v)));
                           },
                           [](ecs::World& w, ecs::Entity e, const void* v) {
                               w.emplace_or_replace<T>(e, *static_cast<const T*>(v));
                           },
                           [](ecs::World& w, ecs::Entity e) -> void* {
                               if (w.has<T>(e)) {
                                   return &w.patch<T>(e);
                               }
                               return &w.emplace<T>(e);
                           }};
        return o;
    }
    virtual void* slot(const Ops& ops) = 0;
};

/// A parsed style: its id and parameter values, applied to any number of entities.
class StyleValue final : public StyleParams {
  public:
    explicit StyleValue(scene::StyleId id = scene::DEFAULT_STYLE) : m_id(id) {}
    StyleValue(const StyleValue& other);
    StyleValue& operator=(const StyleValue& other);
    StyleValue(StyleValue&&) noexcept = default;
    StyleValue& operator=(StyleValue&&) noexcept = default;
    ~StyleValue() override = default;

    [[nodiscard]] scene::StyleId id() const { return m_id; }
    /// Another style with the same parameter values (a preset's values under another style).
    void set_id(scene::StyleId id) { m_id = id; }
    /// Gives the entity this Style and a copy of each parameter component.
    void apply(ecs::World& world, ecs::Entity e) const;

  private:
    void* slot(const Ops& ops) override;
    scene::StyleId m_id;
    std::vector<std::pair<const Ops*, std::shared_ptr<void>>> m_params;
};

/// One registered style. Pure: no GPU calls (the library turns descriptions into pipelines).
class StyleProgram {
  public:
    virtual ~StyleProgram() = default;
    /// The style's name as users write it ("plain", "cel-hsl").
    [[nodiscard]] virtual std::string_view name() const = 0;
    /// Reads the style's keys from a level object, a glTF node's inkwell extras or a preset into
    /// its parameter components (`out.get<MyParams>()`), touching only keys present. Errors name
    /// the file and JSON pointer (JsonReader); keys it leaves unread are warned about.
    virtual Result<void> parse(JsonReader& /*in*/, StyleParams& /*out*/) const { return {}; }
    /// The key bits of an object drawn with this style, from its parameter components (their
    /// defaults when it has none). Equal pipelines must get equal bits.
    [[nodiscard]] virtual std::uint32_t key_bits(const ecs::World& /*world*/,
                                                 ecs::Entity /*e*/) const {
        return default_bits();
    }
    /// The key bits of the style's default parameters (the frozen fallback's variant).
    [[nodiscard]] virtual std::uint32_t default_bits() const { return 0; }
    /// Key bits to prewarm for every scene besides those its objects use (e.g. variants a game
    /// switches to at run time). Default: default_bits().
    [[nodiscard]] virtual std::vector<std::uint32_t> prewarm_bits() const {
        return {default_bits()};
    }
    /// Writes the object's style data (ObjectData::style) from its parameter components.
    virtual void write_object(const ecs::World& /*world*/, ecs::Entity /*e*/,
                              StyleData& /*out*/) const {}
    /// The pipeline for a key of this style (its style_bits as key_bits() packed them).
    [[nodiscard]] virtual gpu::PipelineDesc specialize(const PipelineKey& key,
                                                       const SceneTargets& targets) const = 0;
    /// Load time (Renderer::prepare, after the scene is parsed): creates or updates the GPU
    /// resources the style's shaders read, handing them to the renderer as frame textures
    /// (Renderer::set_frame_texture). The only GPU work a style does; most have none.
    virtual Result<void> prepare_gpu(Renderer& /*renderer*/) const { return {}; }
};

/// Specialisation constant id of surface.glsl's ALPHA_MASK (alpha-tested materials).
inline constexpr std::uint32_t SPEC_ALPHA_MASK = 10;
/// Specialisation constant id of surface.glsl's WRITE_NORMAL (the normal target is written).
inline constexpr std::uint32_t SPEC_WRITE_NORMAL = 11;
/// Specialisation constant id of surface.glsl's WRITE_ID (the geometry target's id is written).
inline constexpr std::uint32_t SPEC_WRITE_ID = 12;
/// Specialisation constant id of surface.glsl's TEXTURED (the base colour texture is sampled).
inline constexpr std::uint32_t SPEC_TEXTURED = 13;
/// Specialisation constant ids of lighting.glsl's LIGHT_COUNT (-1: the frame's count, a loop),
/// LIGHT_TYPES (two bits per light) and LIGHT_SPECULAR (one bit per light with a specular colour).
inline constexpr std::uint32_t SPEC_LIGHT_COUNT = 14;
inline constexpr std::uint32_t SPEC_LIGHT_TYPES = 15;
inline constexpr std::uint32_t SPEC_LIGHT_SPECULAR = 16;
/// Specialisation constant id of lighting.glsl's LIGHT_RANGED (some light has a range).
inline constexpr std::uint32_t SPEC_LIGHT_RANGED = 20;
/// Specialisation constant id of surface.glsl's UNLIT (KHR_materials_unlit material).
inline constexpr std::uint32_t SPEC_UNLIT = 17;
/// Specialisation constant id of surface.glsl's EMISSIVE (the material emits: KEY_EMISSIVE).
inline constexpr std::uint32_t SPEC_EMISSIVE = 18;
/// Specialisation constant id of varyings.glsl's BASE_ENCODED, read by mesh.vert and the fragment
/// shader: v_base_color.rgb holds the base colour sRGB-encoded, encoded once a vertex instead of
/// once a pixel (surface_base_encoded()). Only for styles that read no linear base colour, and
/// untextured materials (a texture multiplies the linear colour): encode_base_per_vertex().
inline constexpr std::uint32_t SPEC_BASE_ENCODED = 19;
/// Specialisation constant id of varyings.glsl's STYLE_IN_ALPHA, read by mesh.vert and the
/// fragment shader: v_base_color.a carries DrawConstants::style.y in place of the material's
/// alpha, and the surface's alpha is 1 (draw_style_y()). Only for opaque keys:
/// style_fits_alpha().
inline constexpr std::uint32_t SPEC_STYLE_IN_ALPHA = 21;

/// The optional varyings between mesh.vert and a scene fragment shader (the INK_VARYING_* bits of
/// styles/common/varyings.glsl); the normal and base colour are always there. lavapipe does not
/// link the two stages, so every varying declared costs each vertex and triangle whether or not
/// a fragment reads it (docs/perf.md): a pipeline declares only the ones it needs.
enum SurfaceVaryings : std::uint8_t {
    VARYING_WORLD = 1u << 0,    ///< v_world_pos: world position and view depth
    VARYING_UV = 1u << 1,       ///< v_uv: texture coordinates
    VARYING_DRAW = 1u << 2,     ///< v_draw: id, light count, style[0].xy (draw_style())
    VARYING_EMISSIVE = 1u << 3, ///< v_emissive: the material's emission
};
/// Every optional varying: what a shader built without INK_VARYINGS declares.
inline constexpr std::uint8_t VARYINGS_ALL = 15;

/// The varyings a scene pipeline with this key needs: what surface.glsl and lighting.glsl read
/// under its flags, targets and light layout (world position for point, spot or specular lights,
/// a light loop of any count and the geometry target; uv when textured; v_draw for the loop and
/// the geometry target; emission when the material emits), plus `style_reads`, what the style's
/// own code reads whatever the key (cel: VARYING_DRAW for its style data).
std::uint8_t surface_varyings(const PipelineKey& key, std::uint8_t style_reads);

/// The SPIR-V file of `source` built with these varyings: "plain.frag" gives "plain.frag.spv"
/// for VARYINGS_ALL, otherwise "plain.frag.v<N>.spv". The source must be listed as VARIED in its
/// ink_add_shaders() call (cmake/shaders.cmake) with the bits its style always reads.
std::string surface_shader(std::string_view source, std::uint8_t varyings);

/// Fills the parts every scene-pass pipeline shares (vertex layout, mesh.vert for `varyings`,
/// cull from the key's flags, depth, the targets the key's target bits name, the alpha-mask,
/// texture, target-write and light-layout constants); styles then set their fragment shader
/// (built with the same varyings: surface_shader()) and constants. A style that leaves
/// `varyings` out gets them all, which any fragment shader that includes surface.glsl matches.
gpu::PipelineDesc scene_pipeline_base(const PipelineKey& key, const SceneTargets& targets,
                                      std::uint8_t varyings = VARYINGS_ALL);

/// For a style whose fragment shader reads the base colour only sRGB-encoded
/// (surface_base_encoded()): sets SPEC_BASE_ENCODED unless the key is textured, so mesh.vert
/// encodes the base colour once a vertex. On lavapipe that is about 3 % of a cel-bands frame.
void encode_base_per_vertex(const PipelineKey& key, gpu::PipelineDesc& desc);

/// Whether a key's draws can pass style[0].y in the base colour's alpha (SPEC_STYLE_IN_ALPHA):
/// they are opaque, neither blended nor alpha-tested, so nothing reads the material's alpha
/// (glTF: an opaque material's alpha is ignored). A style whose fragments read nothing else of
/// v_draw then leaves VARYING_DRAW out of its style reads: one vertex output less.
[[nodiscard]] bool style_fits_alpha(const PipelineKey& key);

} // namespace ink::render
