// The interface between mesh.vert and every scene-pass fragment shader, declared once: the
// includer defines INK_VARYING as `out` (mesh.vert) or `in` (surface.glsl) first.
//
// What a fragment reads most of its draw and of the frame's first light comes as flat
// varyings: lavapipe fetches a uniform or push constant in a fragment shader with a gather per
// lane and component (about 3 M instructions a component per 1280 x 720 frame), a flat varying
// with one load per block of pixels. The interface is kept to what plain and the cel styles
// read: every vertex output costs each vertex and triangle, read or not, and in time more than
// its instruction count says (docs/perf.md); rarer values (uv transform, alpha cutoff, camera,
// shininess, the view matrix, later lights) stay in the push constants and uniforms.
#ifndef INK_VARYINGS_GLSL
#define INK_VARYINGS_GLSL

layout(location = 0) INK_VARYING vec4 v_world_pos; // xyz world position, w view depth
layout(location = 1) INK_VARYING vec3 v_world_normal;
layout(location = 3) INK_VARYING vec2 v_uv;
// x draw.id (the id-target value), y the frame's light count, zw draw.style's float bits: an
// integer varying is copied bit for bit. Read with draw_style().
layout(location = 4) flat INK_VARYING uvec4 v_draw;
layout(location = 5) flat INK_VARYING vec4 v_base_color; // draw.base_color
layout(location = 6) flat INK_VARYING vec4 v_emissive;   // draw.emissive

// Light 0 (lighting.glsl, when FLAT_LIGHTS is 1): a xyz the direction (directional, normalised)
// or the position (point, spot), w the fall-off k; b rgb diffuse, w range; c ambient as in
// GpuLight. A spot light's direction and cone and a specular colour stay in the uniforms.
#define INK_MAX_FLAT_LIGHTS 1
layout(location = 7) flat INK_VARYING vec4 v_light0_a;
layout(location = 8) flat INK_VARYING vec4 v_light0_b;
layout(location = 9) flat INK_VARYING vec4 v_light0_c;

// The draw's style[0].xy (DrawConstants::style).
vec2 draw_style() {
    return uintBitsToFloat(v_draw.zw);
}

#endif
