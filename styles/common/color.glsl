// sRGB transfer functions (IEC 61966-2-1). The cel quantizers act on display-referred
// (sRGB-encoded) values, as the paper's engine did; lighting happens in linear space.
// C++ reference: styles/common/color_math.hpp.
#ifndef INK_COLOR_GLSL
#define INK_COLOR_GLSL

vec3 srgb_encode(vec3 linear) {
    linear = clamp(linear, 0.0, 1.0);
    vec3 lo = linear * 12.92;
    vec3 hi = 1.055 * pow(linear, vec3(1.0 / 2.4)) - 0.055;
    return mix(hi, lo, lessThanEqual(linear, vec3(0.0031308)));
}

vec3 srgb_decode(vec3 encoded) {
    encoded = clamp(encoded, 0.0, 1.0);
    vec3 lo = encoded / 12.92;
    vec3 hi = pow((encoded + 0.055) / 1.055, vec3(2.4));
    return mix(hi, lo, lessThanEqual(encoded, vec3(0.04045)));
}

// Scalar form of srgb_encode (one pow instead of three).
float srgb_encode(float linear) {
    linear = clamp(linear, 0.0, 1.0);
    return linear <= 0.0031308 ? linear * 12.92 : 1.055 * pow(linear, 1.0 / 2.4) - 0.055;
}

#endif
