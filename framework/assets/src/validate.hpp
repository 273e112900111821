#pragma once
// Inkwell's own validation of what tinygltf parsed: the checks tinygltf 2.7.0 skips, reported
// with the JSON path of the offending object. Nothing here reads data a check has not covered.

#include "diagnostics.hpp"
#include "json_prepass.hpp"

#include <ink/assets/load_options.hpp>

#include <tiny_gltf.h>

#include <cmath>
#include <limits>
#include <vector>

namespace ink::assets::detail {

/// Buffers, bufferViews (ranges, byteStride rules) and accessors (component and element types,
/// normalized integers, ranges within their bufferView, sparse storage and indices).
void validate_buffers(const tinygltf::Model& model, const JsonPrepass& prepass,
                      const LoadOptions& options, Diagnostics& diag);

/// Meshes and primitives: modes, attribute and index formats per semantic, equal counts,
/// references to accessors and materials.
void validate_meshes(const tinygltf::Model& model, const JsonPrepass& prepass, Diagnostics& diag);

/// Textures, images and materials: references and the bufferView rules for images.
void validate_materials(const tinygltf::Model& model, Diagnostics& diag);

/// Nodes and scenes (references, one parent per node, no cycles, depth, finite transforms),
/// cameras and KHR_lights_punctual lights.
void validate_nodes(const tinygltf::Model& model, const LoadOptions& options, Diagnostics& diag);

/// Finite once converted to float, as everything downstream is (1e300 is a finite double).
inline bool finite_float(double v) {
    return std::isfinite(v) &&
           std::abs(v) <= static_cast<double>(std::numeric_limits<float>::max());
}

/// Whether every value is finite_float().
inline bool all_finite(const std::vector<double>& values) {
    for (double v : values) {
        if (!finite_float(v)) {
            return false;
        }
    }
    return true;
}

/// The KHR_lights_punctual light a node names: -1 for none, -2 for a `light` that is not an
/// integer (validate_nodes refuses both -2 and an index out of range).
int node_light(const tinygltf::Node& node);

/// Whether `index` refers to an element of an array of `size`.
inline bool valid_index(int index, std::size_t size) {
    return index >= 0 && static_cast<std::size_t>(index) < size;
}

} // namespace ink::assets::detail
