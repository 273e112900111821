#pragma once
// C++ reference of the colour math in color.glsl, hsl.glsl and quantize.glsl: the same formulas,
// in the same order, in float, so tests can compare every GPU pixel with it. Equation numbers
// are those of McMullan & Ooi, "Hand Drawn Rendering" (2012): eq. 3 the cel quantizer,
// eq. 4-9 RGB -> HSL, eq. 10-13 HSL -> RGB.
//
// Colours handed to the quantizers are display-referred (sRGB-encoded) values in [0, 1], as the
// paper's engine used them, so the n_s levels are evenly spaced on screen. Lighting happens in
// linear space before srgb_encode().

#include <glm/glm.hpp>

#include <span>

namespace ink::styles::color {

/// Rec. 709 luminance weights of linear RGB (the cel-bands light intensity).
inline constexpr glm::vec3 LUMA{0.2126f, 0.7152f, 0.0722f};

/// sRGB encoding (IEC 61966-2-1) of a linear colour clamped to [0, 1].
glm::vec3 srgb_encode(glm::vec3 linear);
/// sRGB decoding of an encoded colour clamped to [0, 1].
glm::vec3 srgb_decode(glm::vec3 encoded);
/// The shaders' srgb_encode (color.glsl): the curve's power segment as a fit in x^(1/2),
/// x^(1/4), x^(1/8) and x, within 0.012 / 255 of srgb_encode(), of `linear` clamped to [0, 1].
float srgb_encode_fit(float linear);
/// The smallest linear value that srgb_encode_fit() takes to `encoded` or above (past 1 when
/// none does): a threshold on the shaders' encoded values as a threshold on linear ones.
float srgb_encode_fit_inverse(float encoded);

/// RGB in [0, 1] to HSL (eq. 4-9): hue in turns [0, 1), saturation and lightness in [0, 1].
/// Greys (C = 0) get hue 0 and saturation 0.
glm::vec3 rgb_to_hsl(glm::vec3 rgb);
/// HSL (hue in turns, any value; saturation and lightness in [0, 1]) to RGB (eq. 10-13).
glm::vec3 hsl_to_rgb(glm::vec3 hsl);

/// The paper's cel quantizer (eq. 3): floor(c * n_s + 0.5) / n_s of c clamped to [0, 1]; its
/// results are the n_s + 1 levels 0, 1/n_s, ..., 1.
float quantize(float c, int shades);
/// eq. 3 per channel.
glm::vec3 quantize(glm::vec3 c, int shades);

/// cel-rgb: eq. 3 per channel of the encoded lit colour, never darker than dark_floor times the
/// encoded base colour (so unlit sides keep the object's hue instead of going black).
glm::vec3 cel_rgb(glm::vec3 lit_encoded, glm::vec3 base_encoded, int shades, float dark_floor);
/// cel-hsl: hue kept, saturation and lightness quantized with eq. 3, lightness never below
/// dark_floor.
glm::vec3 cel_hsl(glm::vec3 lit_encoded, int shades, float dark_floor);

/// cel-bands light intensity: the sRGB-encoded luminance of the light (diffuse + specular +
/// ambient, the paper's C_bright), so thresholds are fractions of on-screen brightness.
float band_intensity(glm::vec3 light);
/// Band of an intensity: band i covers [thresholds[i-1], thresholds[i]), band 0 starts at 0 and
/// the last band (bands - 1) has no upper end. `bands` is 1..4.
int band_index(float intensity, const glm::vec4& thresholds, int bands);
/// cel-bands: the encoded base colour times the colour (rgb) of the intensity's band.
glm::vec3 cel_bands(glm::vec3 base_encoded, float intensity, const glm::vec4& thresholds,
                    std::span<const glm::vec4> band_colors, int bands);

} // namespace ink::styles::color
