#pragma once
// Inkwell's per-object style from node extras (Blender custom properties):
//   {"inkwell": {"style": "cel-hsl", "shades": 4, "outline": {"method": "hull", ...}}}
// The schema is in docs/assets.md. Unknown keys warn; bad values are errors.

#include "diagnostics.hpp"

#include <ink/scene/components.hpp>

#include <tiny_gltf.h>

#include <optional>
#include <string>

namespace ink::assets::detail {

/// Applies `extras.inkwell` (if any) over the inherited style and outline. `path` is the JSON
/// path of the extras object. Bad values are recorded as errors in `diag`.
void apply_inkwell_extras(const tinygltf::Value& extras, const std::string& path,
                          std::optional<scene::Style>& style,
                          std::optional<scene::Outline>& outline, Diagnostics& diag);

} // namespace ink::assets::detail
