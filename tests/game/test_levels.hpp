#pragma once
// Small levels for the game's tests, built from the level generator's shapes: as triangle soups
// for the controller, or as glTF files (with a spawn node) for the game binary.

#include "gltf_builder.hpp"
#include "level_geometry.hpp"
#include "shapes.hpp"

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <filesystem>
#include <string>

namespace ink::game::test {

/// A triangle soup under construction.
struct Soup {
    LevelGeometry level;

    /// Adds a mesh moved by `offset` and turned by `yaw_deg` about +Y.
    Soup& add(const scene::MeshData& mesh, const glm::vec3& offset = glm::vec3(0.0f),
              float yaw_deg = 0.0f) {
        const glm::quat q = glm::angleAxis(glm::radians(yaw_deg), glm::vec3(0.0f, 1.0f, 0.0f));
        const auto base = static_cast<std::uint32_t>(level.vertices.size());
        for (const scene::Vertex& v : mesh.vertices) {
            level.vertices.push_back(q * v.position + offset);
        }
        for (const std::uint32_t i : mesh.indices) {
            level.indices.push_back(base + i);
        }
        return *this;
    }
    /// A floor: 100 m x 100 m, 1 m thick, its top at y = 0.
    Soup& floor() { return add(levelgen::make_box({-50.0f, -1.0f, -50.0f}, {50.0f, 0.0f, 50.0f})); }
    /// The player starts here, facing -Z.
    Soup& spawn(const glm::vec3& at, float yaw_deg = 0.0f) {
        level.spawn = at;
        level.spawn_yaw_deg = yaw_deg;
        return *this;
    }
};

/// A glTF node named `name` drawing `mesh` (-1: none), at the origin.
inline levelgen::NodeDesc node(const std::string& name, int mesh = -1) {
    levelgen::NodeDesc n;
    n.name = name;
    n.mesh = mesh;
    return n;
}

/// A ramp of `degrees` rising towards -Z from z = 0, `rise` metres high, 4 m wide.
inline scene::MeshData ramp(float degrees, float rise) {
    const float run = rise / std::tan(glm::radians(degrees));
    return levelgen::make_ramp(run, rise, 4.0f);
}

/// The yaw that turns make_ramp's +X (its rising direction) towards -Z.
inline constexpr float RAMP_TOWARDS_MINUS_Z = 90.0f;

} // namespace ink::game::test
