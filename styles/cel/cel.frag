#version 450
#extension GL_GOOGLE_include_directive : require
// cel-rgb, cel-hsl and cel-bands: the paper's lighting in linear space, then a quantizer on the
// sRGB-encoded result (quantize.glsl). Inputs: surface.glsl varyings, frame lights, ObjectData
// .emissive (w = 1: unlit) and the style data CelStyle writes: style[0].y dark floor, style[1]
// thresholds, style[2 + band] band colours (cel-bands).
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

const int CEL_RGB = 0;
const int CEL_HSL = 1;
const int CEL_BANDS = 2;

void main() {
    vec4 base = surface_base_color();
    vec3 n = surface_normal();
    // Fields are read one by one: copying the whole ObjectData costs every fragment a 272-byte
    // load on drivers that do not drop the unused part.
    vec4 emissive = draw.emissive;
    bool unlit = UNLIT; // KHR_materials_unlit: shaded as if fully lit
    vec3 color;
    if (CEL_MODE == CEL_BANDS) {
        float intensity = 1.0;
        if (!unlit) {
            // Diffuse plus specular: a bright highlight lands in the top band, the classic toon
            // highlight. (Banding the diffuse term alone also ran 1.5x slower on lavapipe.)
            LightSum light = surface_light(n);
            intensity = band_intensity(light.diffuse + light.specular);
        }
        // One load from the storage buffer, indexed by the band (a local array indexed per
        // pixel would go to scratch memory).
        vec3 band =
            objects[v_object].style[2 + band_index(intensity, objects[v_object].style[1], BANDS)].rgb;
        color = srgb_encode(base.rgb) * band;
        if (!unlit && any(greaterThan(emissive.rgb, vec3(0.0)))) {
            // Emission glows on top of the band.
            color = min(color + srgb_encode(emissive.rgb), vec3(1.0));
        }
    } else {
        // The same lit colour as plain.frag, then quantized on screen values.
        vec3 lit = srgb_encode(surface_lit_color(base.rgb, n, emissive));
        float dark_floor = objects[v_object].style[0].y;
        if (CEL_MODE == CEL_RGB) {
            color = cel_rgb(lit, srgb_encode(base.rgb), SHADES, dark_floor);
        } else {
            color = cel_hsl(lit, SHADES, dark_floor);
        }
    }
    o_color = vec4(color, base.a);
    write_gbuffer(n);
}
