#version 450
#extension GL_GOOGLE_include_directive : require
// Vertex shader of every scene-pass style. Inputs: ink::scene::Vertex (position, normal, outline
// normal, uv); object data at objects[gl_InstanceIndex] (drawn with firstInstance = object).
// No specialisation constants.
#include "frame.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_outline_normal;
layout(location = 3) in vec2 a_uv;

layout(location = 0) out vec3 v_world_pos;
layout(location = 1) out vec3 v_world_normal;
layout(location = 2) out vec3 v_view_normal;
layout(location = 3) out vec2 v_uv;
layout(location = 4) flat out uint v_object;
layout(location = 5) flat out int v_light_count; // see lighting.glsl: not read per fragment

void main() {
    vec4 world = objects[gl_InstanceIndex].model * vec4(a_position, 1.0);
    v_world_pos = world.xyz;
    v_world_normal = mat3(objects[gl_InstanceIndex].normal_matrix) * a_normal;
    v_view_normal = mat3(frame.view) * v_world_normal;
    v_uv = a_uv;
    v_object = gl_InstanceIndex;
    v_light_count = int(frame.params.z);
    gl_Position = frame.view_proj * world;
}
