// sRGB transfer functions (IEC 61966-2-1). The cel quantizers act on display-referred
// (sRGB-encoded) values, as the paper's engine did; lighting happens in linear space.
// C++ reference: styles/common/color_math.hpp.
#ifndef INK_COLOR_GLSL
#define INK_COLOR_GLSL

// The curve's power segment 1.055 x^(1/2.4) - 0.055 as a fit in x^(1/2), x^(1/4), x^(1/8) and x,
// within 0.012 / 255 of it over (0.0031308, 1]: three square roots instead of a pow (a log2 and
// an exp2 polynomial per channel on llvmpipe), about 10% of a plain frame.
// (C++ reference: color::srgb_encode_fit.) The fit's coefficients of x^(1/2), x^(1/4), x^(1/8), x:
const vec4 INK_SRGB_FIT = vec4(0.64238559, 0.71208903, -0.33686147, -0.01756997);

vec3 srgb_encode(vec3 linear) {
    linear = clamp(linear, 0.0, 1.0);
    vec3 s1 = sqrt(linear);
    vec3 s2 = sqrt(s1);
    vec3 s3 = sqrt(s2);
    vec3 hi = INK_SRGB_FIT.x * s1 + INK_SRGB_FIT.y * s2 + INK_SRGB_FIT.z * s3 +
              INK_SRGB_FIT.w * linear;
    vec3 lo = linear * 12.92;
    return mix(hi, lo, lessThanEqual(linear, vec3(0.0031308)));
}

vec3 srgb_decode(vec3 encoded) {
    encoded = clamp(encoded, 0.0, 1.0);
    vec3 lo = encoded / 12.92;
    vec3 hi = pow((encoded + 0.055) / 1.055, vec3(2.4));
    return mix(hi, lo, lessThanEqual(encoded, vec3(0.04045)));
}

// Scalar form of srgb_encode.
float srgb_encode(float linear) {
    return srgb_encode(vec3(linear)).x;
}

#endif
