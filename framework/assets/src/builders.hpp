#pragma once
// Turns a validated tinygltf model into Inkwell's CPU types (model.hpp).

#include "diagnostics.hpp"
#include "json_prepass.hpp"
#include "tinygltf_bridge.hpp"

#include <ink/assets/load_options.hpp>
#include <ink/assets/model.hpp>

#include <cstdint>
#include <vector>

namespace ink::assets::detail {

/// Meshes built from glTF primitives.
struct BuiltMeshes {
    std::vector<scene::MeshData> meshes;
    /// For each glTF mesh, the MeshData its drawable primitives became (skipped ones absent).
    std::vector<std::vector<std::uint32_t>> of_gltf_mesh;
};

/// One MeshData per drawable primitive: triangle lists, generated and outline normals, bounds.
/// Skips what cannot be drawn with a warning; records errors (index out of range, limits).
BuiltMeshes build_meshes(const tinygltf::Model& model, const JsonPrepass& prepass,
                         const LoadOptions& options, Diagnostics& diag);

/// Materials, and the base colour images they use decoded (others only probed).
void build_materials(const ParsedGltf& parsed, const JsonPrepass& prepass,
                     const LoadOptions& options, Diagnostics& diag, Model& out);

/// Nodes (transforms, hierarchy, cameras, lights, extras styles), scenes, world bounds and
/// triangle count. Takes the built meshes.
void build_nodes(const tinygltf::Model& model, BuiltMeshes meshes, Diagnostics& diag, Model& out);

} // namespace ink::assets::detail
