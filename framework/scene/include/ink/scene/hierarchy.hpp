#pragma once
// Parent/child relation between entities. Parent and Children are maintained only through
// set_parent / clear_parent (and the hooks they install, which keep both sides consistent when
// an entity is destroyed); do not emplace them by hand.
//
// Re-parenting semantics (Reparent):
//   KeepLocal (default): the local Transform is unchanged, so the entity moves with its new
//     parent (what glTF import and prefab attachment want).
//   KeepWorld: the local Transform is recomputed from the current Transform chain so the world
//     placement stays (what "pick up an object" wants); shear, which a TRS cannot hold, is lost.
// Either way the child's Transform is marked Changed so the next propagation recomputes its
// subtree. Destroying an entity orphans its children (they keep their local Transform and
// become roots); destroy_recursive() removes the whole subtree instead.

#include <ink/core/result.hpp>
#include <ink/ecs/world.hpp>
#include <ink/scene/components.hpp>

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace ink::scene {

/// The entity this one's Transform is relative to.
struct Parent {
    ecs::Entity entity = ecs::NULL_ENTITY;
};

/// Direct children, in attachment order.
struct Children {
    std::vector<ecs::Entity> entities;
};

/// What re-parenting keeps (see the file comment).
enum class Reparent : std::uint8_t {
    KeepLocal, ///< keep the local Transform; the world placement follows the new parent
    KeepWorld, ///< keep the world placement; the local Transform is recomputed
};

/// Makes `parent` the parent of `child`. Fails (and changes nothing) when either is null or
/// stale, when they are the same entity, or when `parent` is a descendant of `child` (a cycle).
Result<void> set_parent(ecs::World& world, ecs::Entity child, ecs::Entity parent,
                        Reparent mode = Reparent::KeepLocal);

/// Detaches `child` from its parent (no-op without one); it becomes a root.
void clear_parent(ecs::World& world, ecs::Entity child, Reparent mode = Reparent::KeepLocal);

/// The parent of `e`, or NULL_ENTITY for a root (or a stale handle).
[[nodiscard]] ecs::Entity parent_of(const ecs::World& world, ecs::Entity e);

/// Whether `ancestor` is a (strict) ancestor of `e`.
[[nodiscard]] bool is_ancestor(const ecs::World& world, ecs::Entity ancestor, ecs::Entity e);

/// `root` and all its descendants, each parent before its children (empty for a stale root).
[[nodiscard]] std::vector<ecs::Entity> subtree(const ecs::World& world, ecs::Entity root);

/// Destroys `root` and all its descendants.
void destroy_recursive(ecs::World& world, ecs::Entity root);

/// The matrix of a Transform: translate * rotate * scale.
[[nodiscard]] glm::mat4 local_matrix(const Transform& transform);

/// World matrix of `e` computed from the Transform chain now (independent of propagation; an
/// entity without Transform counts as identity).
[[nodiscard]] glm::mat4 compute_world_matrix(const ecs::World& world, ecs::Entity e);

/// Splits an affine matrix into translation, rotation and scale (shear is dropped; a negative
/// determinant puts the reflection in scale.x).
[[nodiscard]] Transform decompose(const glm::mat4& matrix);

/// Installs the hooks that keep Parent/Children consistent on removal and destruction.
/// Idempotent; set_parent calls it.
void install_hierarchy_hooks(ecs::World& world);

} // namespace ink::scene
