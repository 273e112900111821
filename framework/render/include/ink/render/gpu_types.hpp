#pragma once
// C++ mirrors of the GPU data layouts in styles/common/frame.glsl (std140 / std430).

#include <glm/glm.hpp>

#include <array>
#include <cstdint>

namespace ink::render {

/// Most lights a frame shades with.
inline constexpr int MAX_LIGHTS = 8;

/// One light as the shaders read it (see frame.glsl GpuLight).
struct GpuLight {
    glm::vec4 position{0.0f};  ///< xyz world position, w type (0 dir, 1 point, 2 spot)
    glm::vec4 direction{0.0f}; ///< xyz direction of travel, w cos(outer cone)
    glm::vec4 diffuse{0.0f};   ///< rgb L_diff, w fall-off k
    glm::vec4 specular{0.0f};  ///< rgb L_spec, w range
    glm::vec4 ambient{0.0f};   ///< rgb L_amb, w cos(inner cone)
};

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
    /// x entity index + 1 (the id target holds this object's index + 1), y flags (OBJECT_*),
    /// z alpha cutoff bits, w outline flags (OUTLINE_*)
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
    std::uint32_t object = 0; ///< index into the frame's ObjectData array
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

} // namespace ink::render
