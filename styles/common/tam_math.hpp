#pragma once
// C++ reference of the tone selection in tam.glsl: the same formulas in the same order, so tests
// can compute the tone every hatched pixel should have.
//
// A TAM of T tones is a ladder of T + 2 nodes: node 0 is paper white, node t + 1 tone t (light
// to dark), node T + 1 full ink. A blend maps the pixel's lightness L (light_lightness: the
// lightness of the light C_bright, sRGB-encoded) to a position x on the ladder; node k then weighs
// max(0, 1 - |x - k|), so at most two adjacent nodes mix and the weights always sum to 1.

#include <ink/styles/hatch_params.hpp>

#include <glm/glm.hpp>

#include <array>
#include <span>

namespace ink::styles::tam_math {

/// Tones a TAM must have for table1 and six-way.
inline constexpr int FIXED_TONES = 6;

/// table1's node brightnesses (1 - ink), node 0 (paper white) to node 7 (full ink): the default
/// TAMs' target tones 0.8 (t + 1) / 6. NOT the paper's Table 1, whose values we could not
/// obtain (docs/styles.md).
inline constexpr std::array<float, FIXED_TONES + 2> TABLE1_BRIGHTNESS{1.0f,
                                                                      1.0f - 0.8f / 6.0f,
                                                                      1.0f - 1.6f / 6.0f,
                                                                      1.0f - 2.4f / 6.0f,
                                                                      1.0f - 3.2f / 6.0f,
                                                                      1.0f - 4.0f / 6.0f,
                                                                      1.0f - 4.8f / 6.0f,
                                                                      0.0f};

/// HSL lightness (eq. 8) of an encoded colour: (max + min) / 2.
float lightness(glm::vec3 encoded);
/// The tone input of a pixel lit by `light` (C_bright, linear): srgb_encode of its lightness
/// (max + min) / 2. For grey light it equals lightness(srgb_encode(light)).
float light_lightness(glm::vec3 light);

/// The ladder position of lightness `l` for a TAM of `tones` tones:
/// two-tone x = (1 - L)(T + 1) in [0, T + 1]; six-way x = 6 (1 - L) in [0, 6] (paper white to
/// the darkest tone, Praun's ladder); table1 x = sum over the 7 intervals of
/// clamp((b_k - L) / (b_k - b_k+1), 0, 1) with b = TABLE1_BRIGHTNESS, in [0, 7].
float ladder(HatchBlend blend, float l, int tones);

/// Weight of node k at ladder position x: max(0, 1 - |x - k|).
float node_weight(float x, int k);

/// The brightness a blend gives at ladder position x when node k has brightness
/// `node_brightness[k]`: sum of node_weight(x, k) * node_brightness[k].
float blend_brightness(float x, std::span<const float> node_brightness);

} // namespace ink::styles::tam_math
