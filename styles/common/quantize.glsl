// The cel quantizers. They act on display-referred (sRGB-encoded) values in [0, 1], as the
// paper's engine did, so the n_s levels are evenly spaced on screen. Shade and band counts come
// in as arguments (the fragment shaders pass specialisation constants).
// C++ reference: styles/common/color_math.hpp.
#ifndef INK_QUANTIZE_GLSL
#define INK_QUANTIZE_GLSL

#include "color.glsl"
#include "hsl.glsl"

// Rec. 709 luminance weights of linear RGB (the cel-bands light intensity).
const vec3 INK_LUMA = vec3(0.2126, 0.7152, 0.0722);

// eq. 3: C_cel = floor(C * n_s + 0.5) / n_s, giving the n_s + 1 levels 0, 1/n_s, ..., 1.
float quantize(float c, int shades) {
    float n = float(shades);
    return floor(clamp(c, 0.0, 1.0) * n + 0.5) / n;
}

vec3 quantize(vec3 c, int shades) {
    return vec3(quantize(c.r, shades), quantize(c.g, shades), quantize(c.b, shades));
}

// cel-rgb: eq. 3 per channel, never darker than dark_floor times the encoded base colour (unlit
// sides keep the object's hue instead of going black).
vec3 cel_rgb(vec3 lit_encoded, vec3 base_encoded, int shades, float dark_floor) {
    return max(quantize(lit_encoded, shades), dark_floor * base_encoded);
}

// The linear value srgb_encode (the shaders' fit, color.glsl) takes to `encoded`: the exact
// curve's decode, refined by Newton's method on the fit. Meant for constants, which fold when
// the pipeline is built; the fit rises everywhere, so one root.
float srgb_encode_inverse(float encoded) {
    float x = srgb_decode(vec3(encoded)).x;
    if (x > 0.0031308) {
        for (int i = 0; i < 3; ++i) {
            float s1 = sqrt(x);
            float s2 = sqrt(s1);
            float s3 = sqrt(s2);
            // d/dx of srgb_encode's power segment (color.glsl, INK_SRGB_FIT).
            float slope = INK_SRGB_FIT.x / (2.0 * s1) + INK_SRGB_FIT.y / (4.0 * s2 * s2 * s2) +
                          INK_SRGB_FIT.z / (8.0 * s3 * s3 * s3 * s3 * s3 * s3 * s3) +
                          INK_SRGB_FIT.w;
            x -= (srgb_encode(x) - encoded) / slope;
        }
    }
    return x;
}

// quantize(srgb_encode(lit), shades) without encoding: eq. 3 rounds the encoded value up at
// (j + 0.5) / n_s, which the linear value passes where srgb_encode reaches it. With n_s a
// specialisation constant those n_s steps fold to constants, so a channel costs n_s compares
// instead of three square roots and the rounding (7-10 % of a cel-rgb frame with n_s = 4 on
// lavapipe, docs/perf.md). The same levels as the encoded path, but for a value within float
// rounding of a step.
vec3 quantize_linear(vec3 lit, int shades) {
    vec3 level = vec3(0.0);
    for (int j = 0; j < shades; ++j) {
        float step_at = srgb_encode_inverse((float(j) + 0.5) / float(shades));
        level += vec3(greaterThanEqual(lit, vec3(step_at)));
    }
    return level / float(shades);
}

// cel-hsl: hue kept, saturation and lightness quantized with eq. 3, lightness never below
// dark_floor. hsl_to_rgb(rgb_to_hsl(c)) with S and L quantized, without computing the hue: a
// colour is m + C u (eq. 13), u = (c - m) / C its place between its smallest and largest channel,
// which the hue alone sets (eq. 11-12). So the result is m' + C' u, with C' and m' from the new
// S and L (eq. 10, 13): the same colours to rounding, without the hue's sextant and wrap-arounds
// (about 4 % less CPU time a cel-hsl frame on lavapipe, docs/perf.md).
vec3 cel_hsl(vec3 lit_encoded, int shades, float dark_floor) {
    vec3 c = lit_encoded;
    float max_c = max(max(c.r, c.g), c.b);
    float min_c = min(min(c.r, c.g), c.b);
    float chroma = max_c - min_c;
    float l = 0.5 * (max_c + min_c);    // eq. 8
    float d = 1.0 - abs(2.0 * l - 1.0); // eq. 9's denominator
    float s = d > 0.0 ? clamp(chroma / d, 0.0, 1.0) : 0.0;
    vec3 u = chroma > 0.0 ? (c - vec3(min_c)) / chroma : vec3(0.0); // greys: hue 0, no chroma
    float s_cel = quantize(s, shades);
    float l_cel = max(quantize(l, shades), dark_floor);
    float chroma_cel = (1.0 - abs(2.0 * l_cel - 1.0)) * s_cel; // eq. 10
    return vec3(l_cel - 0.5 * chroma_cel) + chroma_cel * u;    // eq. 13
}

// cel-bands intensity: sRGB-encoded luminance of the light (diffuse + specular + ambient).
float band_intensity(vec3 light) {
    return srgb_encode(dot(light, INK_LUMA));
}

// The same luminance before encoding, for thresholds given as linear luminance
// (write_cel_params writes them: a compare with those decides as band_intensity's with the
// thresholds, srgb_encode being increasing).
float band_luminance(vec3 light) {
    return dot(light, INK_LUMA);
}

// Band i covers [thresholds[i-1], thresholds[i]); band 0 starts at 0, the last has no upper end.
int band_index(float intensity, vec4 thresholds, int bands) {
    int band = 0;
    for (int i = 0; i < bands - 1; ++i) {
        band += intensity >= thresholds[i] ? 1 : 0;
    }
    return band;
}

#endif
