#pragma once
// C++ mirrors of the GPU data layouts in styles/common/frame.glsl (std140 / std430).

#include <glm/glm.hpp>

#include <array>
#include <cmath>
#include <cstdint>

namespace ink::render {

/// Most lights a frame shades with.
inline constexpr int MAX_LIGHTS = 8;

/// One light as the shaders read it (see frame.glsl GpuLight).
struct GpuLight {
    glm::vec4 position{0.0f};  ///< xyz world position, w type (0 dir, 1 point, 2 spot)
    glm::vec4 direction{0.0f}; ///< xyz direction of travel (any length), w cos(outer cone)
    glm::vec4 diffuse{0.0f};   ///< rgb L_diff, w fall-off k
    glm::vec4 specular{0.0f};  ///< rgb L_spec, w range
    glm::vec4 ambient{0.0f};   ///< rgb L_amb, w cos(inner cone)
};

/// A light's direction of travel as the frame uniforms carry it: xyz made unit length the way
/// lavapipe's normalize() does (x / sqrt((x x + y y) + z z), each step rounded to float), w kept;
/// a zero direction stays zero. The shaders use it as it is: normalising a uniform again in
/// every pixel cost about 4 % of a frame's CPU time under one sun (docs/perf.md).
[[nodiscard]] inline glm::vec4 unit_light_direction(glm::vec4 direction) {
    const float length = std::sqrt((direction.x * direction.x + direction.y * direction.y) +
                                   direction.z * direction.z);
    if (!(length > 0.0f)) {
        return direction;
    }
    return {direction.x / length, direction.y / length, direction.z / length, direction.w};
}

/// Per-frame uniforms (set 0, binding 0).
struct FrameUniforms {
    glm::mat4 view{1.0f};
    glm::mat4 proj{1.0f};
    glm::mat4 view_proj{1.0f};
    glm::vec4 camera_pos{0.0f};
    glm::vec4 viewport{0.0f}; ///< width, height, 1/width, 1/height
    glm::vec4 params{0.0f};   ///< time, shininess, light count, unused
    GpuLight lights[MAX_LIGHTS];
};
static_assert(sizeof(FrameUniforms) == 3 * 64 + 3 * 16 + MAX_LIGHTS * 80);

/// vec4s of per-object data a style owns (ObjectData::style); its shaders give them meaning.
inline constexpr int STYLE_DATA_VEC4S = 8;
/// A style's per-object data (written by StyleProgram::write_object).
using StyleData = std::array<glm::vec4, STYLE_DATA_VEC4S>;

/// Per-object data (set 0, binding 1, indexed by firstInstance).
struct ObjectData {
    glm::mat4 model{1.0f};
    glm::mat4 normal_matrix{1.0f};
    glm::vec4 base_color{1.0f};
    glm::vec4 emissive{0.0f}; ///< w = 1 for unlit
    glm::vec4 uv_transform{0.0f, 0.0f, 1.0f, 1.0f};
    /// x entity index + 1 (the geometry target's id holds this object's index + 1), y flags
    /// (OBJECT_*), z alpha cutoff bits, w outline flags (OUTLINE_*) and the id tag (top
    /// ID_TAG_BITS, with_id_tag)
    glm::uvec4 ids{0u};
    glm::vec4 outline{0.0f}; ///< rgb display-referred colour, w width (pixels or world units)
    StyleData style{};       ///< the style's own data
};
static_assert(sizeof(ObjectData) == 2 * 64 + (5 + STYLE_DATA_VEC4S) * 16);

/// Push constants of a scene-pass draw (frame.glsl DrawConstants): the ObjectData fields every
/// vertex or fragment reads, for one draw. llvmpipe loads push constants once per draw, whereas
/// a storage-buffer read gathers per pixel even at an index uniform over the draw.
struct DrawConstants {
    glm::mat4 model{1.0f};
    glm::vec4 base_color{1.0f};
    glm::vec4 emissive{0.0f}; ///< w = 1 for unlit
    glm::vec4 uv_transform{0.0f, 0.0f, 1.0f, 1.0f};
    /// The object's id-target value, id_target_value(index, ids.w): its ObjectData index + 1 and
    /// its tag (what write_gbuffer writes).
    std::uint32_t id = 0;
    float alpha_cutoff = 0.5f;
    /// ObjectData::style[0].xy: the two values a style reads most, per draw instead of per pixel
    /// (a read of objects[] gathers per pixel on lavapipe).
    glm::vec2 style{0.0f};
};
static_assert(sizeof(DrawConstants) == 128);

/// The push constants of the draw of `object` (its ObjectData at index `index`).
DrawConstants draw_constants(const ObjectData& object, std::uint32_t index);

/// ObjectData::ids.y bits.
inline constexpr std::uint32_t OBJECT_HAS_TEXTURE = 1u << 0;
inline constexpr std::uint32_t OBJECT_HAS_UV = 1u << 1;

/// ObjectData::ids.w bits: which outlines an object asks for (scene::Outline).
inline constexpr std::uint32_t OUTLINE_HULL = 1u << 0;  ///< inverted hull
inline constexpr std::uint32_t OUTLINE_EDGES = 1u << 1; ///< image-space edges
inline constexpr std::uint32_t OUTLINE_WORLD = 1u << 2; ///< width in world units, else pixels

/// An object's id (the geometry target's x, GeometryTexel::id) holds its ObjectData index + 1
/// (0: background) in the low ID_OBJECT_BITS and the object's tag above them. The tag is
/// ObjectData::ids.w's top ID_TAG_BITS, which a pass may set in prepare() for a pass after the
/// scene to read per pixel without a buffer read: the edge pass tags each object that asks for
/// edges with its line look (0: none). Objects past ID_OBJECT_MASK in one frame share ids.
inline constexpr std::uint32_t ID_TAG_BITS = 10;
inline constexpr std::uint32_t ID_OBJECT_BITS = 32 - ID_TAG_BITS;
inline constexpr std::uint32_t ID_OBJECT_MASK = (1u << ID_OBJECT_BITS) - 1u;
/// Largest tag (ids.w >> ID_OBJECT_BITS).
inline constexpr std::uint32_t ID_TAG_MAX = (1u << ID_TAG_BITS) - 1u;
static_assert(ID_OBJECT_BITS == 22 && ID_OBJECT_MASK == 0x3FFFFFu,
              "frame.glsl's INK_ID_OBJECT_BITS and INK_ID_OBJECT_MASK say the same");

/// The id-target value of ObjectData `index` with ObjectData::ids.w `ids_w`.
constexpr std::uint32_t id_target_value(std::uint32_t index, std::uint32_t ids_w) {
    return ((index + 1u) & ID_OBJECT_MASK) | (ids_w & ~ID_OBJECT_MASK);
}
/// The ObjectData index + 1 in an id-target value (0: background).
constexpr std::uint32_t id_target_object(std::uint32_t value) {
    return value & ID_OBJECT_MASK;
}
/// The tag in an id-target value.
constexpr std::uint32_t id_target_tag(std::uint32_t value) {
    return value >> ID_OBJECT_BITS;
}
/// `ids_w` with its tag replaced by `tag` (at most ID_TAG_MAX).
constexpr std::uint32_t with_id_tag(std::uint32_t ids_w, std::uint32_t tag) {
    return (ids_w & ID_OBJECT_MASK) | (tag << ID_OBJECT_BITS);
}
/// One texel of the geometry target (RG32_UINT, frame.glsl's ink_geometry): x the id-target
/// value; y the view normal in octahedral form as two snorm8 (bits 16-31) and the view depth's
/// upper 16 float bits (bits 0-15, rounded: within 0.2 %). Cleared to zero: the background has
/// id 0.
struct GeometryTexel {
    glm::vec3 normal{0.0f}; ///< view-space, unit length on objects
    float depth = 0.0f;     ///< view depth (distance along the view axis)
    std::uint32_t id = 0;   ///< id_target_value
};
/// Texel `index` of a geometry target read back (gpu::read_image: 8 bytes a texel).
GeometryTexel geometry_texel(const std::uint8_t* bytes, std::size_t index);

} // namespace ink::render
