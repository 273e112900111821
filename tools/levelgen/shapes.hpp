#pragma once
// Procedural building blocks for levels: boxes, cylinders, cones, stairs, ramps and an arched
// wall, with texture coordinates in metres (so hatching has the same density on every surface)
// and counter-clockwise front faces.

#include <ink/scene/mesh_data.hpp>

#include <glm/glm.hpp>

namespace ink::levelgen {

/// An axis-aligned box from `lo` to `hi`, one flat face per side.
scene::MeshData make_box(const glm::vec3& lo, const glm::vec3& hi);
/// A capped cylinder around +Y standing on y = 0.
scene::MeshData make_column(float radius, float height, int segments);
/// A cone around +Y standing on y = 0 (with its base disc).
scene::MeshData make_cone(float radius, float height, int segments);
/// A solid flight of `steps` steps rising along +X from x = 0, each `rise` high and `run`
/// deep, `width` wide along Z (centred on z = 0).
scene::MeshData make_stairs(int steps, float rise, float run, float width);
/// A wedge rising along +X from (0, 0) to (length, height), `width` wide along Z (centred).
scene::MeshData make_ramp(float length, float height, float width);
/// A wall block centred on x = 0 and z = 0, standing on y = 0, with a round-headed doorway:
/// `opening` wide, straight sides up to `spring`, then a half circle.
scene::MeshData make_arch_wall(float width, float height, float depth, float opening, float spring,
                               int segments);

/// Appends `part` to `into`, its vertices moved by `offset`.
void append(scene::MeshData& into, const scene::MeshData& part,
            const glm::vec3& offset = glm::vec3(0.0f));
/// Recomputes bounds_min / bounds_max from the vertices.
void update_bounds(scene::MeshData& mesh);

} // namespace ink::levelgen
