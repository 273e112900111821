#version 450
#extension GL_GOOGLE_include_directive : require
// cel-rgb, cel-hsl and cel-bands: the paper's lighting in linear space, then a quantizer on the
// sRGB-encoded result (quantize.glsl, cel.glsl). Inputs: surface.glsl varyings, frame lights,
// ObjectData .emissive (w = 1: unlit) and the style data CelStyle writes: style[0].y dark floor
// (its copy in the push constants, DrawConstants::style, passed on by mesh.vert in v_draw or,
// for opaque draws, in the base colour's alpha: draw_style_y()), style[2 + band] band colours
// and, for cel-bands, its thresholds as linear luminance: the first two at style[0].xy (the
// second, like the dark floor, through draw_style_y()), all of them at style[6] (style[1]
// keeps them as given).
// Specialisation constants: 0 CEL_MODE (0 cel-rgb, 1 cel-hsl, 2 cel-bands), 1 SHADES (n_s of
// cel-rgb / cel-hsl), 2 BANDS (cel-bands band count, 1..4). CEL_MODE is folded away when the
// pipeline is specialised: no per-pixel branch on the style.
#include "frame.glsl"
#include "color.glsl"
#include "lighting.glsl"
#include "quantize.glsl"
#include "surface.glsl"

layout(constant_id = 0) const int CEL_MODE = 0;
layout(constant_id = 1) const int SHADES = 4;
layout(constant_id = 2) const int BANDS = 3;

#include "cel.glsl"

void main() {
    vec4 base = surface_base_color();
    vec3 n = surface_normal();
    // Fields are read one by one: copying the whole ObjectData costs every fragment a 272-byte
    // load on drivers that do not drop the unused part.
    vec4 emissive = v_emissive;
    LightSum light = LightSum(vec3(0.0), vec3(0.0));
    if (!UNLIT) {
        light = surface_light(n);
    }
    o_color = vec4(cel_shade(base, emissive, light, 0), base.a);
    write_gbuffer();
}
