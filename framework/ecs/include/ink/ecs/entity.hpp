#pragma once
// Entity handles and change ticks: the two small value types everything else in the ECS uses.

#include <compare>
#include <cstddef>
#include <cstdint>
#include <functional>

namespace ink::ecs {

/// A handle to an entity: a 20-bit index into the world's slots and a 12-bit version that is
/// bumped each time the index is recycled, so a stale handle is detected rather than aliased.
struct Entity {
    static constexpr std::uint32_t INDEX_BITS = 20;
    static constexpr std::uint32_t VERSION_BITS = 12;
    static constexpr std::uint32_t INDEX_MASK = (1u << INDEX_BITS) - 1;
    static constexpr std::uint32_t VERSION_MASK = (1u << VERSION_BITS) - 1;
    /// Most entities alive at once; the all-ones index is reserved for NULL_ENTITY.
    static constexpr std::uint32_t MAX_ENTITIES = INDEX_MASK;

    std::uint32_t id = 0xffffffffu; ///< version << 20 | index

    /// Packs an index and a version (both masked to their widths).
    static constexpr Entity make(std::uint32_t index, std::uint32_t version) {
        return Entity{((version & VERSION_MASK) << INDEX_BITS) | (index & INDEX_MASK)};
    }
    /// Slot index (0 .. MAX_ENTITIES - 1 for real entities).
    [[nodiscard]] constexpr std::uint32_t index() const { return id & INDEX_MASK; }
    /// Recycling count of the slot, modulo 4096.
    [[nodiscard]] constexpr std::uint32_t version() const { return id >> INDEX_BITS; }
    /// Whether this is NULL_ENTITY (or any handle with the reserved index).
    [[nodiscard]] constexpr bool is_null() const { return index() == INDEX_MASK; }

    friend constexpr bool operator==(Entity, Entity) = default;
    friend constexpr auto operator<=>(Entity, Entity) = default;
};

/// The handle no entity ever has; the default value of Entity.
inline constexpr Entity NULL_ENTITY{};

/// A change tick: the world's counter, advanced once per system run (see World::run_system).
using Tick = std::uint32_t;

/// Ticks older than this (relative to the world's tick) are clamped by World::check_change_ticks,
/// so comparisons stay correct when the 32-bit counter wraps.
inline constexpr Tick MAX_TICK_AGE = 3u << 30;

/// Whether a change stamped `tick` happened after `since` (0 = "never ran": every change counts).
/// Wrap-safe as long as both are at most MAX_TICK_AGE (+ one check interval) older than `now`.
[[nodiscard]] constexpr bool tick_is_newer(Tick tick, Tick since, Tick now) {
    return since == 0 || static_cast<Tick>(now - tick) < static_cast<Tick>(now - since);
}

/// `tick`, or now - MAX_TICK_AGE when it is older than that (see World::check_change_ticks).
[[nodiscard]] constexpr Tick clamp_tick_age(Tick tick, Tick now) {
    return static_cast<Tick>(now - tick) > MAX_TICK_AGE ? now - MAX_TICK_AGE : tick;
}

} // namespace ink::ecs

/// Entities hash as their 32-bit id.
template <>
struct std::hash<ink::ecs::Entity> {
    std::size_t operator()(ink::ecs::Entity e) const noexcept { return e.id; }
};
