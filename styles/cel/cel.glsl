// The cel shading of cel-rgb, cel-hsl and cel-bands as one function, shared by cel.frag and the
// combined style (hatch.frag). The including shader declares the int constants CEL_MODE
// (0 rgb, 1 hsl, 2 bands), SHADES and BANDS (its specialisation constants) first. Needs
// frame.glsl, color.glsl, lighting.glsl, quantize.glsl and surface.glsl.
#ifndef INK_CEL_GLSL
#define INK_CEL_GLSL

const int CEL_RGB = 0;
const int CEL_HSL = 1;
const int CEL_BANDS = 2;
// cel-rgb counts eq. 3's steps on the linear value up to this many shades (quantize_linear).
const int INK_LINEAR_STEPS_MAX = 8;

// The cel colour (display-referred) of a surface lit by `light` (surface_light(n); unused when
// unlit). The style data starts at `first`: [first].y dark floor (cel-bands alone: [0].xy its
// first two thresholds, decoded), [first + 1] thresholds, [first + 2 + band] band colours,
// [first + 6] the thresholds decoded to linear luminance (write_cel_params).
//
// `scaled` false: cel itself (cel.frag, combined with cel first). The quantizers work before
// the encode (quantize_linear up to INK_LINEAR_STEPS_MAX shades, thresholds against linear
// luminance), which spares the lit colour its sRGB encode. `scaled` true: the TAM value `pre`
// multiplies the encoded quantizer input (combined with hatching first), so the quantizers work
// on encoded values. Callers pass literals, so the other path folds away.
vec3 cel_shade_as(vec4 base, vec4 emissive, LightSum light, bool scaled, float pre, int first) {
    bool unlit = UNLIT; // KHR_materials_unlit: shaded as if fully lit
    vec3 light_sum = light.diffuse + light.specular;
    vec3 color;
    if (CEL_MODE == CEL_BANDS) {
        // Diffuse plus specular: a bright highlight lands in the top band, the classic toon
        // highlight. (Banding the diffuse term alone also ran 1.5x slower on lavapipe.)
        float intensity;
        vec4 thresholds;
        if (scaled) {
            intensity = (unlit ? 1.0 : band_intensity(light_sum)) * pre;
            thresholds = draw_object.object.style[first + 1];
        } else {
            // Up to three bands cel.frag reads its thresholds from the push constants' copy
            // (v_draw), or, when the base colour's alpha carries the second, the first from the
            // object's block: a gather per pixel costs less than v_draw's per-vertex traffic.
            intensity = unlit ? 1.0 : band_luminance(light_sum);
            vec2 first_two = STYLE_IN_ALPHA
                                 ? vec2(draw_object.object.style[first + 6].x, draw_style_y())
                                 : draw_style();
            thresholds = first == 0 && BANDS <= 3 ? vec4(first_two, 1.0, 1.0)
                                                  : draw_object.object.style[first + 6];
        }
        // One load from the object's uniform block, indexed by the band (a local array indexed
        // per pixel would go to scratch memory).
        int band = band_index(intensity, thresholds, BANDS);
        color = surface_base_encoded(base) * draw_object.object.style[first + 2 + band].rgb;
        // Emission glows on top of the band. A select, not an if: lavapipe 22.3 recompiles a
        // shader whose branch depends on push constants alone at every push (docs/perf.md).
        bool glow = EMISSIVE && !unlit && any(greaterThan(emissive.rgb, vec3(0.0)));
        color = glow ? min(color + srgb_encode(emissive.rgb), vec3(1.0)) : color;
    } else {
        // The same lit colour as plain.frag (surface_lit_color), then quantized on screen
        // values.
        vec3 lit = unlit ? base.rgb : base.rgb * light_sum + emissive.rgb;
        // From the push constants when the cel data leads the style data (cel-rgb, cel-hsl).
        float dark_floor = first == 0 ? draw_style_y() : draw_object.object.style[first].y;
        // Counting steps beats encoding up to about 8 shades on lavapipe (docs/perf.md).
        if (CEL_MODE == CEL_RGB && !scaled && SHADES <= INK_LINEAR_STEPS_MAX) {
            color = max(quantize_linear(lit, SHADES), dark_floor * srgb_encode(base.rgb));
        } else if (CEL_MODE == CEL_RGB) {
            color = cel_rgb(srgb_encode(lit) * pre, srgb_encode(base.rgb), SHADES, dark_floor);
        } else {
            color = cel_hsl(srgb_encode(lit) * pre, SHADES, dark_floor);
        }
    }
    return color;
}

// Cel shading as is.
vec3 cel_shade(vec4 base, vec4 emissive, LightSum light, int first) {
    return cel_shade_as(base, emissive, light, false, 1.0, first);
}

// Cel shading of the lit colour's encoded value times `pre`.
vec3 cel_shade_scaled(vec4 base, vec4 emissive, LightSum light, float pre, int first) {
    return cel_shade_as(base, emissive, light, true, pre, first);
}

#endif
