#version 450
#extension GL_GOOGLE_include_directive : require
// plain: per-pixel lit base colour (the paper's Figure 1 baseline and the performance baseline).
// Inputs: surface.glsl varyings, frame lights. No specialisation constants.
#include "frame.glsl"
#include "color.glsl"
#include "lighting.glsl"
#include "surface.glsl"

void main() {
    vec4 base = surface_base_color();
    vec3 n = surface_normal();
    vec3 linear = surface_lit_color(base.rgb, n, v_emissive);
    o_color = vec4(srgb_encode(linear), base.a);
    write_gbuffer();
}
