#pragma once
// Everything about the JSON that must be checked before tinygltf parses it: nesting depth and
// size (its parser recurses and allocates per value), the asset version, required extensions,
// buffer and image URIs, and the few valid constructs tinygltf 2.7.0 wrongly refuses.

#include "diagnostics.hpp"
#include "safe_fs.hpp"

#include <ink/assets/load_options.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>

namespace ink::assets::detail {

/// What the pre-pass found and changed.
struct JsonPrepass {
    /// JSON to hand to tinygltf when the original had to be changed; empty otherwise.
    std::string rewritten;
    /// (mesh, primitive) -> indices accessor that has no bufferView (all zeros or sparse, valid
    /// glTF that tinygltf refuses); removed from tinygltf's copy, read by us.
    std::map<std::pair<int, int>, int> detached_indices;
    /// Accessors whose `type` is not a glTF type: a placeholder for tinygltf, an error if used.
    std::map<int, std::string> unknown_type_accessors;
    /// Images whose file is missing (already warned about): dropped without another word.
    std::set<int> missing_images;
    /// Images some material uses as its base colour (the only ones decoded).
    std::set<int> base_color_images;
    /// Extensions the file uses (for "ignored" warnings).
    std::set<std::string> extensions_used;

    /// The indices accessor of primitive `p` of mesh `m`: the detached one if there is one,
    /// else what tinygltf read (`indices`, -1 for none).
    [[nodiscard]] int indices_of(int m, int p, int indices) const {
        auto it = detached_indices.find({m, p});
        return it != detached_indices.end() ? it->second : indices;
    }
};

/// Checks nesting depth and counts values in one pass over the bytes, without recursion or
/// allocation; also refuses a UTF-8 byte order mark (glTF forbids it). Returns the count.
std::optional<std::uint64_t> scan_json(std::string_view json, const LoadOptions& options,
                                       Diagnostics& diag);

/// Parses the JSON (`json_values` from scan_json), checks it, and sanitises a copy for
/// tinygltf. `bin_bytes` is the GLB BIN chunk's size (nullopt for .gltf and GLBs without one).
std::optional<JsonPrepass> prepass_json(std::string_view json, std::uint64_t json_values, bool glb,
                                        std::optional<std::uint64_t> bin_bytes,
                                        const FolderJail& jail, const LoadOptions& options,
                                        Diagnostics& diag);

/// Extensions Inkwell honours; a file requiring any other is refused as Unsupported.
bool is_supported_extension(std::string_view name);

} // namespace ink::assets::detail
