// Tonal Art Map sampling and tone selection (Praun et al. 2001, with the paper's lighting).
// A TAM of T tones is a ladder of T + 2 nodes (0 paper white, t + 1 tone t, T + 1 full ink),
// packed in RGBA8 layers of one 2D array texture at set 0, binding 2 (the renderer's frame
// texture 0): layer j of a TAM holds nodes 3j, 3j + 1, 3j + 2, 3j + 3 in R, G, B, A, so two
// adjacent nodes always share a texel. A blend maps the lightness L of C_bright to a ladder
// position x; node k weighs max(0, 1 - |x - k|). Grey values are display-referred brightness
// (255 = paper). Needs color.glsl. C++ reference: styles/common/tam_math.hpp.
#ifndef INK_TAM_GLSL
#define INK_TAM_GLSL

layout(set = 0, binding = 2) uniform sampler2DArray u_tam;

const int TAM_TWO_TONE = 0;
const int TAM_TABLE1 = 1;
const int TAM_SIX_WAY = 2;

// The tone input of a pixel: the lightness (eq. 8, (max + min) / 2) of the light C_bright,
// sRGB-encoded, so the blends work on display values as the cel quantizers do. For grey light
// it is exactly the HSL lightness of the encoded colour; one pow() instead of two.
float tam_light_lightness(vec3 c) {
    return srgb_encode(0.5 * (max(max(c.r, c.g), c.b) + min(min(c.r, c.g), c.b)));
}

// table1's node brightnesses b0..b7 (TABLE1_BRIGHTNESS in tam_math.hpp): intervals k = 0..6
// run from b_k down to b_k+1.
const vec4 TAM_T1_HI0 = vec4(1.0, 1.0 - 0.8 / 6.0, 1.0 - 1.6 / 6.0, 1.0 - 2.4 / 6.0);
const vec3 TAM_T1_HI1 = vec3(1.0 - 3.2 / 6.0, 1.0 - 4.0 / 6.0, 1.0 - 4.8 / 6.0);
const vec4 TAM_T1_LO0 = vec4(1.0 - 0.8 / 6.0, 1.0 - 1.6 / 6.0, 1.0 - 2.4 / 6.0, 1.0 - 3.2 / 6.0);
const vec3 TAM_T1_LO1 = vec3(1.0 - 4.0 / 6.0, 1.0 - 4.8 / 6.0, 0.0);

// Ladder position of lightness l; `top` = T + 1 of the object's TAM. `blend` is a
// specialisation constant, so only one branch survives.
float tam_ladder(int blend, float l, float top) {
    l = clamp(l, 0.0, 1.0);
    if (blend == TAM_TABLE1) {
        vec4 a = clamp((TAM_T1_HI0 - l) / (TAM_T1_HI0 - TAM_T1_LO0), 0.0, 1.0);
        vec3 b = clamp((TAM_T1_HI1 - l) / (TAM_T1_HI1 - TAM_T1_LO1), 0.0, 1.0);
        return dot(a, vec4(1.0)) + dot(b, vec3(1.0));
    }
    if (blend == TAM_SIX_WAY) {
        return 6.0 * (1.0 - l);
    }
    return top * (1.0 - l);
}

// Weights of the nodes first .. first + 3 (one packed texel) at ladder position x.
vec4 tam_weights(float x, float first) {
    return clamp(1.0 - abs(vec4(x) - (vec4(first) + vec4(0.0, 1.0, 2.0, 3.0))), 0.0, 1.0);
}

// The blended brightness of the TAM whose first layer is `base` at texture coordinate uv, with
// its screen derivatives dx, dy. two-tone and table1: one fetch (the texel holding nodes
// floor(x) and floor(x) + 1); six-way: two fetches (nodes 0..6: paper and all six tones).
// Explicit gradients: the coordinates scale with per-object data, and lavapipe (Mesa 22.3)
// reads storage buffers as 0 in helper invocations, so implicit derivatives of such values
// are garbage on triangle edges (blurred, too-coarse mips there). Callers derive dx, dy from
// varyings only.
float tam_value(int blend, vec2 uv, vec2 dx, vec2 dy, float base, float x, float top) {
    if (blend == TAM_SIX_WAY) {
        vec4 wb = tam_weights(x, 3.0);
        wb.x = 0.0; // node 3 is counted in the first texel
        return dot(textureGrad(u_tam, vec3(uv, base), dx, dy), tam_weights(x, 0.0)) +
               dot(textureGrad(u_tam, vec3(uv, base + 1.0), dx, dy), wb);
    }
    float layer = floor(min(floor(x), top - 1.0) / 3.0);
    return dot(textureGrad(u_tam, vec3(uv, base + layer), dx, dy), tam_weights(x, 3.0 * layer));
}

#endif
