#pragma once
// Hashing of raw bytes (FNV-1a, 64-bit) for POD keys and cache lookups.

#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>

namespace ink {

/// FNV-1a over a byte range; stable across runs (used for on-disk cache keys).
constexpr std::uint64_t hash_bytes(std::span<const std::byte> bytes,
                                   std::uint64_t seed = 0xcbf29ce484222325ull) {
    std::uint64_t h = seed;
    for (std::byte b : bytes) {
        h ^= static_cast<std::uint64_t>(b);
        h *= 0x100000001b3ull;
    }
    return h;
}

/// A type whose bytes are its value: trivially copyable, no padding.
template <class T>
concept UniqueBytes = std::has_unique_object_representations_v<T>;

/// Hashes a trivially copyable value with no padding as its bytes.
template <UniqueBytes T>
std::uint64_t hash_pod(const T& value, std::uint64_t seed = 0xcbf29ce484222325ull) {
    return hash_bytes(std::as_bytes(std::span<const T, 1>(&value, 1)), seed);
}

/// Mixes a second hash into a first (boost-style, 64-bit).
constexpr std::uint64_t hash_combine(std::uint64_t a, std::uint64_t b) {
    return a ^ (b + 0x9e3779b97f4a7c15ull + (a << 12) + (a >> 4));
}

} // namespace ink
