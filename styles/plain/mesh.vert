#version 450
#extension GL_GOOGLE_include_directive : require
// Vertex shader of every scene-pass style. Inputs: ink::scene::Vertex (position, normal, uv; the
// pipelines leave the outline normal, which only the hull reads, out of their vertex input:
// gpu::VertexLayout::MeshSurface); the draw's push constants (draw.glsl); the frame uniforms.
// Outputs: varyings.glsl, with the draw's values a fragment reads as flat varyings; built once
// per varying set (INK_VARYINGS, mesh.vert.vN.spv). No specialisation constants.
#define INK_VARYING out
#define INK_VERTEX_STAGE
#include "frame.glsl"
#include "draw.glsl"
#include "varyings.glsl"
#include "color.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
#if INK_HAS_VARYING(INK_VARYING_UV)
layout(location = 3) in vec2 a_uv; // left out of the vertex input with v_uv
#endif

void main() {
    vec4 world = draw.model * vec4(a_position, 1.0);
    // The inverse transpose of the model's 3x3 as its cofactor matrix over the determinant:
    // three cross products from the push constants instead of a normal matrix gathered from
    // objects[] per vertex.
    mat3 m = mat3(draw.model);
    mat3 cofactor = mat3(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1]));
    v_world_normal = cofactor * a_normal / dot(m[0], cofactor[0]);
#if INK_HAS_VARYING(INK_VARYING_WORLD)
    // The view depth interpolates linearly from the vertices' (the view is a rigid transform).
    v_world_pos = vec4(world.xyz, -(frame.view * world).z);
#endif
#if INK_HAS_VARYING(INK_VARYING_UV)
    v_uv = a_uv;
#endif
#if INK_HAS_VARYING(INK_VARYING_DRAW)
    v_draw = uvec4(draw.id, uint(frame.params.z), floatBitsToUint(draw.style));
#endif
    v_base_color = vec4(BASE_ENCODED ? srgb_encode(draw.base_color.rgb) : draw.base_color.rgb,
                        STYLE_IN_ALPHA ? draw.style.y : draw.base_color.a);
#if INK_HAS_VARYING(INK_VARYING_EMISSIVE)
    v_emissive = draw.emissive;
#endif
    gl_Position = frame.view_proj * world;
}
