#include "common/tam_math.hpp"

#include "common/color_math.hpp"

#include <algorithm>
#include <cmath>

namespace ink::styles::tam_math {

float lightness(glm::vec3 c) {
    return 0.5f * (std::max({c.r, c.g, c.b}) + std::min({c.r, c.g, c.b})); // eq. 8
}

float light_lightness(glm::vec3 light) {
    return color::srgb_encode(glm::vec3(lightness(light))).r;
}

float ladder(HatchBlend blend, float l, int tones) {
    l = std::clamp(l, 0.0f, 1.0f);
    switch (blend) {
    case HatchBlend::Table1: {
        float x = 0.0f;
        for (std::size_t k = 0; k + 1 < TABLE1_BRIGHTNESS.size(); ++k) {
            const float hi = TABLE1_BRIGHTNESS[k];
            const float lo = TABLE1_BRIGHTNESS[k + 1];
            x += std::clamp((hi - l) / (hi - lo), 0.0f, 1.0f);
        }
        return x;
    }
    case HatchBlend::SixWay:
        return static_cast<float>(FIXED_TONES) * (1.0f - l);
    case HatchBlend::TwoTone:
        break;
    }
    return static_cast<float>(tones + 1) * (1.0f - l);
}

float node_weight(float x, int k) {
    return std::max(0.0f, 1.0f - std::abs(x - static_cast<float>(k)));
}

float blend_brightness(float x, std::span<const float> node_brightness) {
    float sum = 0.0f;
    for (std::size_t k = 0; k < node_brightness.size(); ++k) {
        sum += node_weight(x, static_cast<int>(k)) * node_brightness[k];
    }
    return sum;
}

} // namespace ink::styles::tam_math
