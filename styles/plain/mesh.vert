#version 450
#extension GL_GOOGLE_include_directive : require
// Vertex shader of every scene-pass style. Inputs: ink::scene::Vertex (position, normal, uv; the
// pipelines leave the outline normal, which only the hull reads, out of their vertex input:
// gpu::VertexLayout::MeshSurface); the draw's model matrix from its push constants (draw.glsl).
// No specialisation constants.
#include "frame.glsl"
#include "draw.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 3) in vec2 a_uv;

layout(location = 0) out vec3 v_world_pos;
layout(location = 1) out vec3 v_world_normal;
layout(location = 3) out vec2 v_uv;
layout(location = 4) flat out int v_light_count; // see lighting.glsl: not read per fragment

void main() {
    vec4 world = draw.model * vec4(a_position, 1.0);
    v_world_pos = world.xyz;
    // The inverse transpose of the model's 3x3 as its cofactor matrix over the determinant:
    // three cross products from the push constants instead of a normal matrix gathered from
    // objects[] per vertex.
    mat3 m = mat3(draw.model);
    mat3 cofactor = mat3(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1]));
    v_world_normal = cofactor * a_normal / dot(m[0], cofactor[0]);
    v_uv = a_uv;
    v_light_count = int(frame.params.z);
    gl_Position = frame.view_proj * world;
}
