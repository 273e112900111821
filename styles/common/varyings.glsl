// The interface between mesh.vert and every scene-pass fragment shader, declared once: the
// includer defines INK_VARYING as `out` (mesh.vert) or `in` (surface.glsl) first.
//
// What a fragment reads most of its draw comes as flat varyings: lavapipe fetches a uniform or
// push constant in a fragment shader with a gather per lane and component (about 3 M
// instructions a component per 1280 x 720 frame), a flat varying with one load per block of
// pixels. The interface is kept small: every vertex output costs each vertex and triangle in
// memory traffic, which an instruction count does not show (docs/perf.md: passing the first
// light this way too ran fewer instructions and more slowly). Rarer values (uv transform,
// alpha cutoff) and the frame's (camera, lights, view) stay in the push constants and uniforms.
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

// The draw's style[0].xy (DrawConstants::style).
vec2 draw_style() {
    return uintBitsToFloat(v_draw.zw);
}

#endif
