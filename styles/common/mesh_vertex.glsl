// The vertex shader of every scene-pass style (mesh.vert, mesh_style.vert). Inputs:
// ink::scene::Vertex (position, normal, uv); the draw's model matrix from its push constants
// (draw.glsl). Forwards the draw's per-object values and the frame's lights to the fragment
// shader as flat varyings (forward.glsl); mesh_style.vert also the object's style data.
// Specialisation constants: the light layout (14-16) and STYLE_VEC4S (18), forward.glsl.
#ifndef INK_MESH_VERTEX_GLSL
#define INK_MESH_VERTEX_GLSL

#define INK_FORWARD_OUT
#include "frame.glsl"
#include "color.glsl"
#include "draw.glsl"
#include "forward.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 3) in vec2 a_uv;

layout(location = 0) out vec3 v_world_pos;
layout(location = 1) out vec3 v_world_normal;
layout(location = 3) out vec2 v_uv;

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
    forward_draw();
    gl_Position = frame.view_proj * world;
}

#endif
