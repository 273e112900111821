#pragma once
// Mesh processing shared by the glTF loader and procedural mesh builders: primitive modes to
// triangle lists, generated normals, outline normals, bounds, mirrored winding.

#include <ink/scene/mesh_data.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace ink::assets {

/// glTF primitive modes that make triangles.
enum class TriangleMode : std::uint8_t { List, Strip, Fan };

/// Converts a strip or fan (or a list, dropping a trailing partial triangle) to a triangle
/// list with the glTF winding rules; fewer than 3 indices give an empty list.
std::vector<std::uint32_t> to_triangle_list(std::span<const std::uint32_t> indices,
                                            TriangleMode mode);

/// Sets every vertex normal to the angle-weighted sum of the faces that use that vertex:
/// smooth where vertices are shared, flat where the author split them.
void generate_normals(scene::MeshData& mesh);

/// Sets outline_normal to the angle-weighted normal of all faces around each position, so all
/// vertices at one position (a cube corner's three) share it; falls back to the vertex normal
/// where the faces cancel out.
void compute_outline_normals(scene::MeshData& mesh);

/// Sets bounds_min / bounds_max from the vertices (both zero for an empty mesh).
void compute_bounds(scene::MeshData& mesh);

/// Reverses every triangle's winding (for meshes drawn under a mirroring transform).
void reverse_winding(scene::MeshData& mesh);

} // namespace ink::assets
