#pragma once
// Inkwell's per-object look in node extras (Blender custom properties):
//   {"inkwell": {"style": "cel-hsl", "shades": 4, "outline": {"method": "hull", ...}}}
// The loader only merges each node's object over its parent's (docs/assets.md); the values are
// read at import by render::parse_look, the parser levels and presets share.

#include "diagnostics.hpp"

#include <ink/assets/model.hpp>

#include <tiny_gltf.h>

#include <string>

namespace ink::assets::detail {

/// A tinygltf value as JSON (extras are kept as written).
nlohmann::json to_json(const tinygltf::Value& value);

/// Merges `extras.inkwell` (if any) over the node's inherited object. `path` is the JSON path
/// of the extras object; an `inkwell` that is not an object is an error in `diag`.
void merge_inkwell_extras(const tinygltf::Value& extras, const std::string& path, Node& node,
                          Diagnostics& diag);

} // namespace ink::assets::detail
