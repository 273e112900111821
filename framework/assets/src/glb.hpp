#pragma once
// The GLB container, parsed and checked by us before tinygltf sees it (tinygltf 2.7.0 misses
// several layout errors and throws on others).

#include "diagnostics.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace ink::assets::detail {

/// The chunks of a checked GLB file, as views into the file's bytes.
struct GlbChunks {
    std::span<const unsigned char> stream; ///< the file up to its declared length
    std::string_view json;
    std::optional<std::span<const unsigned char>> bin; ///< absent, or at least 1 byte
    /// Whether the file is exactly header + JSON chunk (+ BIN chunk), the layout tinygltf
    /// reads; otherwise a canonical copy is built for it.
    bool canonical = true;
};

/// Whether the bytes start with the GLB magic "glTF".
bool is_glb(std::span<const unsigned char> bytes);

/// Checks the header and chunk layout (the validator's GLB_* rules); errors go to `diag`.
std::optional<GlbChunks> parse_glb(std::span<const unsigned char> bytes, Diagnostics& diag);

/// A GLB with exactly a JSON chunk (padded with spaces) and an optional BIN chunk.
std::vector<unsigned char> build_glb(std::string_view json,
                                     std::optional<std::span<const unsigned char>> bin);

} // namespace ink::assets::detail
