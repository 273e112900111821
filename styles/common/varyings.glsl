// The interface between mesh.vert and every scene-pass fragment shader, declared once: the
// includer defines INK_VARYING as `out` (mesh.vert) or `in` (surface.glsl) first.
//
// What a fragment reads of its draw and of the frame comes as flat varyings: lavapipe fetches a
// uniform or push constant in a fragment shader with a gather per lane and component (about
// 3 M instructions a component per 1280 x 720 frame), and a flat varying with one load per block
// of pixels. The vertex shader reads each value once per vertex.
#ifndef INK_VARYINGS_GLSL
#define INK_VARYINGS_GLSL

// Specialisation constants 11 and 12: the frame's passes read the normal / object id, so the
// pipeline has the geometry target and surface.glsl writes it (both are set together).
// Otherwise nothing of it is computed.
layout(constant_id = 11) const bool WRITE_NORMAL = false;
layout(constant_id = 12) const bool WRITE_ID = false;
// Specialisation constant 13: the object's material has a texture and its mesh UVs (the key's
// KEY_TEXTURED). llvmpipe runs both sides of a branch, so untextured pipelines have no sampling.
layout(constant_id = 13) const bool TEXTURED = false;

layout(location = 0) INK_VARYING vec4 v_world_pos; // xyz world position, w view depth
layout(location = 1) INK_VARYING vec3 v_world_normal;
layout(location = 2) INK_VARYING vec3 v_view_normal; // when the geometry target is written
layout(location = 3) INK_VARYING vec2 v_uv;
layout(location = 4) flat INK_VARYING uvec2 v_ids; // x draw.id, y the frame's light count
layout(location = 5) flat INK_VARYING vec4 v_base_color;   // draw.base_color
layout(location = 6) flat INK_VARYING vec4 v_emissive;     // draw.emissive
layout(location = 7) flat INK_VARYING vec4 v_uv_transform; // draw.uv_transform, when TEXTURED
layout(location = 8) flat INK_VARYING vec4 v_draw; // xy draw.style, z alpha cutoff, w shininess
layout(location = 9) flat INK_VARYING vec3 v_camera_pos;

// The first FLAT_LIGHTS lights (lighting.glsl) in three vec4s each: a xyz the direction
// (directional, normalised) or the position (point, spot), w the fall-off k; b rgb diffuse,
// w range; c ambient as in GpuLight. A spot light's direction and cone and a specular colour
// stay in the frame uniforms. Two lights, and three vec4s each, because lavapipe does not link
// the stages: every declared fragment input is set up for every triangle, read or not (about
// 0.35 M instructions a vec4 on the floor's 100,000 triangles), against about 3 M a component
// per 1280 x 720 frame for a uniform.
#define INK_MAX_FLAT_LIGHTS 2
layout(location = 10) flat INK_VARYING vec4 v_light0_a;
layout(location = 11) flat INK_VARYING vec4 v_light0_b;
layout(location = 12) flat INK_VARYING vec4 v_light0_c;
layout(location = 13) flat INK_VARYING vec4 v_light1_a;
layout(location = 14) flat INK_VARYING vec4 v_light1_b;
layout(location = 15) flat INK_VARYING vec4 v_light1_c; // 16 locations: the Vulkan minimum

#endif
