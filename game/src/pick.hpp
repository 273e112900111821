#pragma once
// What the crosshair is on: the object whose bounds a view ray meets. The bounds are each
// object's mesh box under its world matrix; the level's collision ray says where the first
// surface is, and of the boxes that hold that point the smallest wins (a crate on the ground
// is the crate, not the ground, and nothing behind a wall is picked). Without a surface hit
// (objects that do not collide) the box the ray enters first wins.

#include <ink/ecs/entity.hpp>

#include <glm/glm.hpp>

#include <optional>
#include <span>

namespace ink::game {

/// An object's mesh bounds and where they are.
struct PickBox {
    ecs::Entity entity;
    glm::mat4 world{1.0f};
    glm::vec3 lo{0.0f}; ///< mesh space
    glm::vec3 hi{0.0f};
};

/// A view ray; `direction` need not be unit length (distances are in its lengths).
struct PickRay {
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};
    float max_distance = 50.0f;
    /// Where the ray meets the level's collision geometry first; nullopt: nothing.
    std::optional<float> surface;
};

/// How far (in the surface distance) a box may sit from the surface hit and still hold it.
inline constexpr float PICK_TOLERANCE = 0.02f;

/// The picked object, nullopt when the ray meets none within its distance.
std::optional<ecs::Entity> pick(std::span<const PickBox> boxes, const PickRay& ray);

} // namespace ink::game
