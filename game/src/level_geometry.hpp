#pragma once
// What the game reads from a level besides its looks: the collision triangles (every mesh of
// the default scene in world space, except nodes whose extras say "collide": false, which
// holds for their children too) and the spawn point (the first node, depth first, named
// "spawn" or with extras "spawn": true; the player stands at its origin, facing its -Z axis).

#include <ink/assets/model.hpp>
#include <ink/core/result.hpp>

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace ink::game {

/// A level as the simulation sees it.
struct LevelGeometry {
    std::vector<glm::vec3> vertices;    ///< world space
    std::vector<std::uint32_t> indices; ///< three per triangle
    glm::vec3 spawn{0.0f};              ///< feet
    float spawn_yaw_deg = 0.0f;         ///< 0 faces -Z, positive turns left
    std::string spawn_node;             ///< the spawn node's name
    std::size_t colliding_nodes = 0;    ///< nodes whose meshes collide
    std::size_t ignored_nodes = 0;      ///< nodes with meshes left out by "collide": false
};

/// Reads the collision triangles and the spawn point of a loaded level; `file` prefixes errors
/// ("level.gltf: no spawn point ...", "level.gltf: /nodes/4/extras/collide: must be true or
/// false").
Result<LevelGeometry> level_geometry(const assets::Model& model, const std::string& file);

} // namespace ink::game
