#pragma once
// Built-in procedural meshes (inkwell-render --mesh, tests, the demo scene).

#include <ink/scene/mesh_data.hpp>

#include <optional>
#include <string_view>

namespace ink::render {

/// UV sphere of radius r centred at the origin.
scene::MeshData make_sphere(float radius = 1.0f, int segments = 64, int rings = 32);
/// Torus around the Y axis.
scene::MeshData make_torus(float major = 1.0f, float minor = 0.4f, int major_segments = 96,
                           int minor_segments = 48);
/// Axis-aligned cube with split vertices per face (flat normals); the outline normals of the
/// copies of a corner are equal.
scene::MeshData make_cube(float half = 1.0f);
/// Plane in XZ facing +Y, subdivided `divisions` times per side.
scene::MeshData make_plane(float half = 1.0f, int divisions = 1);

/// (p, q) torus knot: a tube of radius `tube` along the knot curve around a torus of radius 1.
scene::MeshData make_torus_knot(int p = 2, int q = 3, float tube = 0.18f, int segments = 256,
                                int sides = 24);
/// Capped cylinder along Y from -half_height to +half_height.
scene::MeshData make_cylinder(float radius = 0.5f, float half_height = 1.0f, int segments = 48);

/// A built-in mesh by name ("sphere", "torus", "cube", "plane", "knot", "cylinder"); `detail`
/// multiplies the tessellation (1 = the defaults above; the cube ignores it).
std::optional<scene::MeshData> make_named_mesh(std::string_view name, float detail = 1.0f);

} // namespace ink::render
