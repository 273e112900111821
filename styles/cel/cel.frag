#version 450
#extension GL_GOOGLE_include_directive : require
// cel-rgb, cel-hsl and cel-bands: the paper's lighting in linear space, then a quantizer on the
// sRGB-encoded result (quantize.glsl). Inputs: surface.glsl varyings, frame lights, ObjectData
// .style.y (dark floor), .thresholds and .band_colors (cel-bands), .emissive (w = 1: unlit).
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
    ObjectData obj = objects[v_object];
    bool unlit = obj.emissive.w > 0.5; // KHR_materials_unlit: shaded as if fully lit
    vec3 base_encoded = srgb_encode(base.rgb);
    vec3 color;
    if (CEL_MODE == CEL_BANDS) {
        if (unlit) {
            color = cel_bands(base_encoded, 1.0, obj.thresholds, obj.band_colors, BANDS);
        } else {
            vec3 view_dir = normalize(frame.camera_pos.xyz - v_world_pos);
            float intensity = band_intensity(gather_light(v_world_pos, n, view_dir).diffuse);
            color = cel_bands(base_encoded, intensity, obj.thresholds, obj.band_colors, BANDS);
            // Emission glows on top of the band (specular is left out: classic toon).
            color = min(color + srgb_encode(obj.emissive.rgb), vec3(1.0));
        }
    } else {
        // The same lit colour as plain.frag, then quantized on screen values.
        vec3 linear = base.rgb;
        if (!unlit) {
            vec3 view_dir = normalize(frame.camera_pos.xyz - v_world_pos);
            LightSum light = gather_light(v_world_pos, n, view_dir);
            linear = base.rgb * (light.diffuse + light.specular) + obj.emissive.rgb;
        }
        vec3 lit = srgb_encode(linear);
        if (CEL_MODE == CEL_RGB) {
            color = cel_rgb(lit, base_encoded, SHADES, obj.style.y);
        } else {
            color = cel_hsl(lit, SHADES, obj.style.y);
        }
    }
    o_color = vec4(color, base.a);
    write_gbuffer(n);
}
