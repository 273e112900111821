#version 450
#extension GL_GOOGLE_include_directive : require
// Vertex shader of every scene-pass style. Inputs: ink::scene::Vertex (position, normal, uv; the
// pipelines leave the outline normal, which only the hull reads, out of their vertex input:
// gpu::VertexLayout::MeshSurface); the draw's push constants (draw.glsl); the frame uniforms.
// Outputs: varyings.glsl, with the draw's and the frame's values a fragment reads as flat
// varyings. Specialisation constants: lighting.glsl's light layout and FLAT_LIGHTS.
#define INK_VARYING out
#include "frame.glsl"
#include "draw.glsl"
#include "lighting.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 3) in vec2 a_uv;

// Light I's flat varyings (varyings.glsl).
#define INK_WRITE_FLAT_LIGHT(I)                                                                  \
    if (I < FLAT_LIGHTS) {                                                                       \
        GpuLight light = frame.lights[I];                                                        \
        bool directional = int((LIGHT_TYPES >> (2 * I)) & 3u) == INK_LIGHT_DIRECTIONAL;          \
        v_light##I##_a = vec4(directional ? normalize(light.direction.xyz) : light.position.xyz, \
                              light.diffuse.w);                                                  \
        v_light##I##_b = vec4(light.diffuse.rgb, light.specular.w);                              \
        v_light##I##_c = light.ambient;                                                          \
    }

void main() {
    vec4 world = draw.model * vec4(a_position, 1.0);
    // The inverse transpose of the model's 3x3 as its cofactor matrix over the determinant:
    // three cross products from the push constants instead of a normal matrix gathered from
    // objects[] per vertex.
    mat3 m = mat3(draw.model);
    mat3 cofactor = mat3(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1]));
    v_world_normal = cofactor * a_normal / dot(m[0], cofactor[0]);
    // View depth and normal interpolate linearly from the vertices' (the view is a rigid
    // transform): the fragment shader does not read the view matrix.
    v_world_pos = vec4(world.xyz, -(frame.view * world).z);
    if (WRITE_NORMAL || WRITE_ID) {
        v_view_normal = mat3(frame.view) * v_world_normal;
    }
    v_uv = a_uv;
    v_ids = uvec2(draw.id, uint(frame.params.z));
    v_base_color = draw.base_color;
    v_emissive = draw.emissive;
    if (TEXTURED) {
        v_uv_transform = draw.uv_transform;
    }
    v_draw = vec4(draw.style, draw.alpha_cutoff, frame.params.y);
    v_camera_pos = frame.camera_pos.xyz;
    INK_WRITE_FLAT_LIGHT(0)
    INK_WRITE_FLAT_LIGHT(1)
    gl_Position = frame.view_proj * world;
}
