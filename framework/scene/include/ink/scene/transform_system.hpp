#pragma once
// Transform propagation: writes WorldTransform = parent's WorldTransform * local Transform,
// parent-first, for every entity whose Transform changed since the last propagation and for
// its whole subtree. Unchanged subtrees are skipped: nothing in them is recomputed or written
// (their WorldTransforms keep their change ticks); finding that out costs one sequential tick
// read per node.
//
// It walks a flattened copy of the hierarchy (parents before children) kept in the world and
// patched in place by the hierarchy hooks on every structural edit. The first run, and a run
// after many edits have left it sparse, rebuild it: that recomputes every node and reorders the
// Transform and WorldTransform pools into walk order, so references to those two components do
// not survive a propagation (like any structural change).
//
// "Changed" is the ECS change tick: emplace, emplace_or_replace, patch, mark_changed, a
// non-const view over Transform, and set_parent / clear_parent all count. Plain get<Transform>()
// writes are not seen (use patch()). An entity with Transform but no WorldTransform gets one.
// An entity without Transform in the middle of a chain passes its parent's matrix through.

#include <ink/ecs/schedule.hpp>
#include <ink/ecs/world.hpp>

#include <cstddef>
#include <string_view>

namespace ink::scene {

/// World resource with the propagation's own last-run tick and what its last run did.
struct TransformPropagation {
    ecs::Tick last_run = 0;   ///< changes after this tick are picked up by the next run
    std::size_t updated = 0;  ///< WorldTransforms written by the last run
    std::size_t subtrees = 0; ///< dirty subtree roots the last run started from
    std::size_t rebuilds = 0; ///< times the flattened hierarchy was rebuilt so far
};

/// Name under which add_transform_system registers propagate_transforms.
inline constexpr std::string_view TRANSFORM_SYSTEM = "propagate_transforms";

/// Propagates changed transforms (see the file comment). Keeps its own last-run tick in the
/// TransformPropagation resource, so it works the same inside or outside a Schedule.
/// INK_CHECK when called while a view iterates Transform or WorldTransform.
void propagate_transforms(ecs::World& world);

/// Registers propagate_transforms in Stage::PostUpdate as TRANSFORM_SYSTEM.
void add_transform_system(ecs::Schedule& schedule);

} // namespace ink::scene
