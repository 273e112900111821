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
//
// INK_VARYINGS (render::SurfaceVaryings, default all) says which of the optional varyings the
// pair declares: lavapipe does not link the stages, so a varying nobody reads still costs its
// traffic. The build compiles mesh.vert and the styles that opt in once per set (name.vN.spv,
// cmake/shaders.cmake), and render::surface_varyings() picks the set a pipeline needs. A
// varying left out reads as the constant below, which is what it would hold there.
#ifndef INK_VARYINGS_GLSL
#define INK_VARYINGS_GLSL

#define INK_VARYING_WORLD 1    // v_world_pos: lights other than directional, specular, geometry
#define INK_VARYING_UV 2       // v_uv: textured materials, hatching
#define INK_VARYING_DRAW 4     // v_draw: geometry target, a light loop of any count, style data
#define INK_VARYING_EMISSIVE 8 // v_emissive: materials that emit
#ifndef INK_VARYINGS
#define INK_VARYINGS 15
#endif
#define INK_HAS_VARYING(bit) ((INK_VARYINGS & (bit)) != 0)

#if INK_HAS_VARYING(INK_VARYING_WORLD)
layout(location = 0) INK_VARYING vec4 v_world_pos; // xyz world position, w view depth
#elif !defined(INK_VERTEX_STAGE)
const vec4 v_world_pos = vec4(0.0);
#endif
layout(location = 1) INK_VARYING vec3 v_world_normal;
#if INK_HAS_VARYING(INK_VARYING_UV)
layout(location = 3) INK_VARYING vec2 v_uv;
#elif !defined(INK_VERTEX_STAGE)
const vec2 v_uv = vec2(0.0);
#endif
// x draw.id (the id-target value), y the frame's light count, zw draw.style's float bits: an
// integer varying is copied bit for bit. Read with draw_style().
#if INK_HAS_VARYING(INK_VARYING_DRAW)
layout(location = 4) flat INK_VARYING uvec4 v_draw;
#elif !defined(INK_VERTEX_STAGE)
const uvec4 v_draw = uvec4(0u);
#endif
// draw.base_color; its rgb sRGB-encoded when BASE_ENCODED (render::SPEC_BASE_ENCODED, which
// pipelines set only where no linear base colour is read and no texture multiplies it).
layout(location = 5) flat INK_VARYING vec4 v_base_color;
layout(constant_id = 19) const bool BASE_ENCODED = false;
// Specialisation constant 21 (render::SPEC_STYLE_IN_ALPHA): v_base_color.a carries draw.style.y
// instead of the material's alpha, which opaque draws do not show (the surface reads alpha 1).
// A style whose fragments read only that of v_draw then needs no v_draw: one flat uvec4 less
// for every vertex and triangle (docs/perf.md). Read it with draw_style_y().
layout(constant_id = 21) const bool STYLE_IN_ALPHA = false;
#if INK_HAS_VARYING(INK_VARYING_EMISSIVE)
layout(location = 6) flat INK_VARYING vec4 v_emissive; // draw.emissive
#elif !defined(INK_VERTEX_STAGE)
const vec4 v_emissive = vec4(0.0); // KEY_EMISSIVE unset: the material's emissive is zero
#endif

#ifndef INK_VERTEX_STAGE
// The draw's style[0].xy (DrawConstants::style).
vec2 draw_style() {
    return uintBitsToFloat(v_draw.zw);
}

// The draw's style[0].y, wherever the pipeline passes it.
float draw_style_y() {
    return STYLE_IN_ALPHA ? v_base_color.a : draw_style().y;
}
#endif

#endif
