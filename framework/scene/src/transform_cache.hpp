#pragma once
// Private to ink_scene: the flattened hierarchy transform propagation walks.
//
// Slots hold every entity with a Transform in an order where each slot's parent slot (nearest
// ancestor with a Transform) comes first, with the packed positions of its Transform and
// WorldTransform. Propagation is then one forward pass with independent memory accesses.
// Pools move elements only on removal; a removal hook patches the one moved position when it
// can, otherwise the pools' layout versions differ and propagation repairs the positions.
// Structural edits are applied in place: a re-linked subtree moves to the end of the slots
// (leaving dead slots behind), so parents still come first. Propagation rebuilds when half
// the slots are dead.

#include <ink/ecs/world.hpp>

#include <cstdint>
#include <vector>

namespace ink::scene::detail {

/// World resource: the flattened hierarchy (see the file comment).
struct TransformCache {
    static constexpr std::int32_t NO_SLOT = -1;

    struct Slot {
        ecs::Entity entity;  ///< NULL_ENTITY: a dead slot (its Transform was removed)
        std::uint32_t tpos;  ///< position in the Transform pool
        std::uint32_t wpos;  ///< position in the WorldTransform pool, or NONE (added lazily)
        std::int32_t parent; ///< parent slot, or NO_SLOT for a root
        bool force;          ///< recompute even if the Transform did not change
    };

    std::vector<Slot> slots;
    std::vector<std::uint32_t> slot_of; ///< by entity index; verify with slots[s].entity
    std::vector<std::uint8_t> dirty;    ///< per slot, during a propagation
    std::size_t dead = 0;
    bool valid = false;
    std::uint32_t transform_layout = 0; ///< Transform pool layout the positions match
    std::uint32_t world_layout = 0;     ///< WorldTransform pool layout the positions match

    /// Slot of `e`, or NO_SLOT.
    [[nodiscard]] std::int32_t find(ecs::Entity e) const {
        const std::uint32_t i = e.index();
        if (i >= slot_of.size() || slot_of[i] >= slots.size() || slots[slot_of[i]].entity != e) {
            return NO_SLOT;
        }
        return static_cast<std::int32_t>(slot_of[i]);
    }
    /// Records that `e` lives in slot `s`.
    void bind(ecs::Entity e, std::size_t s) {
        if (e.index() >= slot_of.size()) {
            slot_of.resize(e.index() + 1, 0xffffffffu);
        }
        slot_of[e.index()] = static_cast<std::uint32_t>(s);
    }
    /// Forces a rebuild at the next propagation.
    void invalidate() { valid = false; }
};

/// The world's cache, or nullptr before the first propagation.
inline TransformCache* transform_cache(ecs::World& world) {
    return world.try_resource<TransformCache>();
}

/// Nearest slot among `e` and its ancestors, or NO_SLOT.
std::int32_t effective_slot(const ecs::World& world, const TransformCache& cache, ecs::Entity e);

/// Moves the slots of `root`'s subtree to the end (parents first), under `parent_slot`,
/// creating slots for nodes that gained a Transform; they are all recomputed next time.
void relink_subtree(const ecs::World& world, TransformCache& cache, ecs::Entity root,
                    std::int32_t parent_slot);

} // namespace ink::scene::detail
