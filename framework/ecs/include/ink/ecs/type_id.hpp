#pragma once
// Process-wide dense ids for component, resource and event types; the world indexes its
// storage vectors with them instead of hashing type_info.

#include <cstdint>
#include <type_traits>

namespace ink::ecs {

namespace detail {
/// Hands out 0, 1, 2, ... (thread-safe).
std::uint32_t next_type_id();

template <class T>
std::uint32_t type_id_of() {
    static const std::uint32_t id = next_type_id();
    return id;
}
} // namespace detail

/// The dense id of T (cv-qualifiers and references ignored); stable for the process lifetime.
template <class T>
std::uint32_t type_id() {
    return detail::type_id_of<std::remove_cvref_t<T>>();
}

} // namespace ink::ecs
