#include "common/color_math.hpp"

#include <algorithm>
#include <cmath>

namespace ink::styles::color {
namespace {

// GLSL's mod(): x - y * floor(x / y), which differs from std::fmod for negative x.
float glsl_mod(float x, float y) {
    return x - y * std::floor(x / y);
}

float encode1(float x) {
    x = std::clamp(x, 0.0f, 1.0f);
    return x <= 0.0031308f ? x * 12.92f : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

float decode1(float x) {
    x = std::clamp(x, 0.0f, 1.0f);
    return x <= 0.04045f ? x / 12.92f : std::pow((x + 0.055f) / 1.055f, 2.4f);
}

} // namespace

glm::vec3 srgb_encode(glm::vec3 linear) {
    return {encode1(linear.r), encode1(linear.g), encode1(linear.b)};
}

glm::vec3 srgb_decode(glm::vec3 encoded) {
    return {decode1(encoded.r), decode1(encoded.g), decode1(encoded.b)};
}

float srgb_encode_fit(float linear) {
    const float x = std::clamp(linear, 0.0f, 1.0f);
    if (x <= 0.0031308f) {
        return x * 12.92f;
    }
    const float s1 = std::sqrt(x);
    const float s2 = std::sqrt(s1);
    const float s3 = std::sqrt(s2);
    return 0.64238559f * s1 + 0.71208903f * s2 - 0.33686147f * s3 - 0.01756997f * x;
}

float srgb_encode_fit_inverse(float encoded) {
    if (srgb_encode_fit(1.0f) < encoded) {
        return std::nextafter(1.0f, 2.0f);
    }
    // Bisection over the floats of [0, 1]: the fit rises, so the first float that reaches.
    float low = 0.0f;
    float high = 1.0f;
    if (srgb_encode_fit(low) >= encoded) {
        return low;
    }
    while (std::nextafter(low, high) < high) {
        const float mid = low + 0.5f * (high - low);
        if (srgb_encode_fit(mid) >= encoded) {
            high = mid;
        } else {
            low = mid;
        }
    }
    return high;
}

glm::vec3 rgb_to_hsl(glm::vec3 c) {
    const float max_c = std::max(std::max(c.r, c.g), c.b); // eq. 4: M = max(R, G, B)
    const float min_c = std::min(std::min(c.r, c.g), c.b); // eq. 5: m = min(R, G, B)
    const float chroma = max_c - min_c;                    // eq. 6: C = M - m
    // eq. 7: H' by the sextant of the largest channel, H = 60 deg * H' (here in turns).
    float h = 0.0f;
    if (chroma > 0.0f) {
        if (max_c == c.r) {
            h = glsl_mod((c.g - c.b) / chroma, 6.0f);
        } else if (max_c == c.g) {
            h = (c.b - c.r) / chroma + 2.0f;
        } else {
            h = (c.r - c.g) / chroma + 4.0f;
        }
        h = h / 6.0f;
        h = h - std::floor(h); // mod() may round up to exactly 6
    }
    const float l = 0.5f * (max_c + min_c); // eq. 8: L = (M + m) / 2
    // eq. 9: S = C / (1 - |2L - 1|), 0 for black and white where the denominator vanishes.
    const float d = 1.0f - std::abs(2.0f * l - 1.0f);
    const float s = d > 0.0f ? std::clamp(chroma / d, 0.0f, 1.0f) : 0.0f;
    return {h, s, l};
}

glm::vec3 hsl_to_rgb(glm::vec3 hsl) {
    const float l = hsl.z;
    const float chroma = (1.0f - std::abs(2.0f * l - 1.0f)) * hsl.y;       // eq. 10
    const float hp = glsl_mod(hsl.x, 1.0f) * 6.0f;                         // H' = H / 60 deg
    const float x = chroma * (1.0f - std::abs(glsl_mod(hp, 2.0f) - 1.0f)); // eq. 11
    glm::vec3 rgb1;                                                        // eq. 12
    if (hp < 1.0f) {
        rgb1 = {chroma, x, 0.0f};
    } else if (hp < 2.0f) {
        rgb1 = {x, chroma, 0.0f};
    } else if (hp < 3.0f) {
        rgb1 = {0.0f, chroma, x};
    } else if (hp < 4.0f) {
        rgb1 = {0.0f, x, chroma};
    } else if (hp < 5.0f) {
        rgb1 = {x, 0.0f, chroma};
    } else {
        rgb1 = {chroma, 0.0f, x};
    }
    const float m = l - 0.5f * chroma; // eq. 13: (R, G, B) = (R1 + m, G1 + m, B1 + m)
    return rgb1 + glm::vec3(m);
}

float quantize(float c, int shades) {
    const auto n = static_cast<float>(shades);
    return std::floor(std::clamp(c, 0.0f, 1.0f) * n + 0.5f) / n; // eq. 3
}

glm::vec3 quantize(glm::vec3 c, int shades) {
    return {quantize(c.r, shades), quantize(c.g, shades), quantize(c.b, shades)};
}

glm::vec3 cel_rgb(glm::vec3 lit_encoded, glm::vec3 base_encoded, int shades, float dark_floor) {
    return glm::max(quantize(lit_encoded, shades), dark_floor * base_encoded);
}

glm::vec3 cel_hsl(glm::vec3 lit_encoded, int shades, float dark_floor) {
    glm::vec3 hsl = rgb_to_hsl(lit_encoded);
    hsl.y = quantize(hsl.y, shades);
    hsl.z = std::max(quantize(hsl.z, shades), dark_floor);
    return hsl_to_rgb(hsl);
}

float band_intensity(glm::vec3 light) {
    return encode1(glm::dot(light, LUMA));
}

int band_index(float intensity, const glm::vec4& thresholds, int bands) {
    int band = 0;
    for (int i = 0; i < bands - 1; ++i) {
        band += intensity >= thresholds[i] ? 1 : 0;
    }
    return band;
}

glm::vec3 cel_bands(glm::vec3 base_encoded, float intensity, const glm::vec4& thresholds,
                    std::span<const glm::vec4> band_colors, int bands) {
    const int band = band_index(intensity, thresholds, bands);
    return base_encoded * glm::vec3(band_colors[static_cast<std::size_t>(band)]);
}

} // namespace ink::styles::color
