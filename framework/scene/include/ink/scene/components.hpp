#pragma once
// The framework's components. The renderer and the style system read only these.
// Components are plain aggregates; systems give them meaning.

#include <ink/core/handle.hpp>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <array>
#include <cstdint>
#include <string>

namespace ink::scene {

/// Local transform relative to the parent (or the world when there is none).
struct Transform {
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f}; ///< w, x, y, z
    glm::vec3 scale{1.0f};
};

/// World-space matrix computed from the Transform chain in post_update; do not write it.
struct WorldTransform {
    glm::mat4 matrix{1.0f};
};

/// A human-readable name (from glTF nodes, or set by game code).
struct Name {
    std::string value;
};

/// Something to draw: a mesh and its material, both owned by the renderer's pools.
struct Renderable {
    MeshHandle mesh;
    MaterialHandle material;
    bool visible = true;
};

/// Id of a registered style (render::StyleLibrary assigns them in registration order).
using StyleId = std::uint8_t;
/// The first style an application registers: what objects without a Style are drawn with.
inline constexpr StyleId DEFAULT_STYLE = 0;

/// Which registered style draws an object. The style's parameters are components of their own,
/// owned by the style (e.g. styles::CelParams); an absent one means the style's defaults.
struct Style {
    StyleId id = DEFAULT_STYLE;
};

/// Image-space or object-space outline of one object.
enum class OutlineMethod : std::uint8_t {
    Hull,  ///< inverted hull: back faces pushed out along the outline normals
    Edges, ///< Sobel edges on depth + normals, masked to this object
    Both,
};

/// Units of Outline::width.
enum class OutlineUnit : std::uint8_t {
    Pixels, ///< constant on screen across distance, field of view and resolution
    World,  ///< scene units; shrinks with distance
};

/// Per-object outline; absent or enabled = false means no outline.
struct Outline {
    bool enabled = true;
    OutlineMethod method = OutlineMethod::Hull;
    OutlineUnit unit = OutlineUnit::Pixels;
    float width = 2.0f;
    glm::vec3 color{0.0f};
};

/// Projection type of a Camera.
enum class Projection : std::uint8_t { Perspective, Orthographic };

/// A camera; the view matrix is the inverse of its entity's WorldTransform (looks down -Z).
struct Camera {
    Projection projection = Projection::Perspective;
    float yfov = 0.8f;   ///< radians, perspective
    float aspect = 0.0f; ///< 0: use the render target's aspect
    float xmag = 1.0f;   ///< orthographic half-width
    float ymag = 1.0f;   ///< orthographic half-height
    float znear = 0.05f;
    float zfar = 1000.0f; ///< perspective: 0 means infinite
    bool active = true;   ///< the first active camera renders
};

/// Kind of a Light.
enum class LightType : std::uint8_t { Directional, Point, Spot };

/// A light after the paper's model: C = DFO * (L_diff*diffuse + L_spec*specular + L_amb) with
/// the diffuse fall-off DFO = min(k / r^2, 1) for point and spot lights (1 for directional).
/// Directional lights shine along their entity's -Z axis.
struct Light {
    LightType type = LightType::Point;
    glm::vec3 diffuse{1.0f};    ///< L_diff
    glm::vec3 specular{1.0f};   ///< L_spec
    glm::vec3 ambient{0.05f};   ///< L_amb
    float falloff_k = 10000.0f; ///< k of the diffuse fall-off
    float range = 0.0f;         ///< 0: unlimited
    float inner_cone = 0.0f;    ///< spot, radians
    float outer_cone = 0.785f;  ///< spot, radians
};

} // namespace ink::scene
