#pragma once
// The level's collision geometry: one static triangle mesh in a Bullet collision world (a BVH
// over the triangles) and the two queries the character controller is built on: a swept
// capsule (continuous, so nothing tunnels at any speed) and the contacts of a capsule at rest
// (to push it out of geometry it overlaps). No Bullet type appears in this header.

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace ink::game {

/// A vertical capsule: its lowest point (the feet) and size.
struct Capsule {
    float radius = 0.3f;
    float height = 1.8f; ///< from the lowest to the highest point, >= 2 * radius
};

/// The first thing a swept capsule meets.
struct SweepHit {
    bool hit = false;
    float fraction = 1.0f;  ///< of the sweep, in [0, 1]
    glm::vec3 normal{0.0f}; ///< unit, from the surface towards the capsule
    glm::vec3 point{0.0f};  ///< world contact point
};

/// What a ray meets first.
struct RayHit {
    bool hit = false;
    float fraction = 1.0f;  ///< of the ray, in [0, 1]
    glm::vec3 normal{0.0f}; ///< the face's unit normal, on the side the ray came from
};

/// One overlap of a capsule at rest with the level.
struct Contact {
    float depth = 0.0f;     ///< how far it is inside (> 0), metres
    glm::vec3 normal{0.0f}; ///< unit, the direction that takes the capsule out
};

/// Static level triangles and queries against them.
class CollisionWorld {
  public:
    /// A world of the triangles `indices` (three per triangle) over `vertices` (world space).
    /// Degenerate triangles are dropped.
    CollisionWorld(std::vector<glm::vec3> vertices, std::vector<std::uint32_t> indices);
    CollisionWorld(const CollisionWorld&) = delete;
    CollisionWorld& operator=(const CollisionWorld&) = delete;
    ~CollisionWorld();

    /// Sweeps `capsule` with its feet moving from `from` to `to`.
    [[nodiscard]] SweepHit sweep(const Capsule& capsule, const glm::vec3& from,
                                 const glm::vec3& to) const;
    /// Casts a ray from `from` to `to`.
    [[nodiscard]] RayHit ray(const glm::vec3& from, const glm::vec3& to) const;
    /// Where `capsule` with its feet at `feet` overlaps the level (deepest first).
    [[nodiscard]] std::vector<Contact> contacts(const Capsule& capsule,
                                                const glm::vec3& feet) const;

    /// Triangles kept.
    [[nodiscard]] std::size_t triangle_count() const;
    /// Bounds of the triangles (both 0 when there are none).
    [[nodiscard]] glm::vec3 bounds_min() const { return m_lo; }
    [[nodiscard]] glm::vec3 bounds_max() const { return m_hi; }

  private:
    struct Bullet;
    std::unique_ptr<Bullet> m_bullet;
    glm::vec3 m_lo{0.0f};
    glm::vec3 m_hi{0.0f};
};

} // namespace ink::game
