// The cel shading of cel-rgb, cel-hsl and cel-bands as one function, shared by cel.frag and the
// combined style (hatch.frag). The including shader declares the int constants CEL_MODE
// (0 rgb, 1 hsl, 2 bands), SHADES and BANDS (its specialisation constants) first. Needs
// frame.glsl, color.glsl, lighting.glsl, quantize.glsl and surface.glsl.
#ifndef INK_CEL_GLSL
#define INK_CEL_GLSL

const int CEL_RGB = 0;
const int CEL_HSL = 1;
const int CEL_BANDS = 2;

// The cel colour (display-referred) of a surface lit by `light` (surface_light(n); unused when
// unlit). The style data starts at `first`: [first].y dark floor (cel-bands alone: [0].xy its
// first two thresholds), [first + 1] thresholds,
// [first + 2 + band] band colours (write_cel_params). `pre` multiplies the quantizer's input:
// 1 for cel itself, the TAM value when hatching comes before the cel quantizer.
vec3 cel_shade(vec4 base, vec4 emissive, LightSum light, float pre, int first) {
    bool unlit = UNLIT; // KHR_materials_unlit: shaded as if fully lit
    vec3 color;
    if (CEL_MODE == CEL_BANDS) {
        // Diffuse plus specular: a bright highlight lands in the top band, the classic toon
        // highlight. (Banding the diffuse term alone also ran 1.5x slower on lavapipe.)
        float intensity = unlit ? 1.0 : band_intensity(light.diffuse + light.specular);
        intensity *= pre;
        // One load from the object's uniform block, indexed by the band (a local array indexed
        // per pixel would go to scratch memory).
        // Up to three bands the thresholds come from the push constants (cel-bands writes its
        // first two at style[0].xy); four, or the combined style, read them from the block.
        vec4 thresholds = first == 0 && BANDS <= 3 ? vec4(draw_style(), 1.0, 1.0)
                                                  : draw_object.object.style[first + 1];
        int band = band_index(intensity, thresholds, BANDS);
        color = srgb_encode(base.rgb) * draw_object.object.style[first + 2 + band].rgb;
        // Emission glows on top of the band. A select, not an if: lavapipe 22.3 recompiles a
        // shader whose branch depends on push constants alone at every push (docs/perf.md).
        bool glow = EMISSIVE && !unlit && any(greaterThan(emissive.rgb, vec3(0.0)));
        color = glow ? min(color + srgb_encode(emissive.rgb), vec3(1.0)) : color;
    } else {
        // The same lit colour as plain.frag (surface_lit_color), then quantized on screen
        // values.
        vec3 lit = unlit ? base.rgb : base.rgb * (light.diffuse + light.specular) + emissive.rgb;
        vec3 encoded = srgb_encode(lit) * pre;
        // From the push constants when the cel data leads the style data (cel-rgb, cel-hsl).
        float dark_floor = first == 0 ? draw_style().y : draw_object.object.style[first].y;
        if (CEL_MODE == CEL_RGB) {
            color = cel_rgb(encoded, srgb_encode(base.rgb), SHADES, dark_floor);
        } else {
            color = cel_hsl(encoded, SHADES, dark_floor);
        }
    }
    return color;
}

#endif
