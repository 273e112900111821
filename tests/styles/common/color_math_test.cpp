// Unit tests of the C++ reference of the cel colour math (styles/common/color_math.hpp): known
// conversions, round trips, the quantizers' levels and idempotence, the dark floor, the bands.
#include "common/color_math.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <vector>

namespace {

using namespace ink::styles::color;

constexpr float EPS = 1e-6f;

void expect_vec_near(glm::vec3 actual, glm::vec3 expected, float tol, const char* what) {
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(actual[i], expected[i], tol)
            << what << " channel " << i << ": got (" << actual.r << ", " << actual.g << ", "
            << actual.b << "), want (" << expected.r << ", " << expected.g << ", " << expected.b
            << ")";
    }
}

// Every point of an (n+1)^3 grid over the RGB cube, corners included.
std::vector<glm::vec3> rgb_grid(int n) {
    std::vector<glm::vec3> out;
    out.reserve(static_cast<std::size_t>((n + 1) * (n + 1) * (n + 1)));
    for (int r = 0; r <= n; ++r) {
        for (int g = 0; g <= n; ++g) {
            for (int b = 0; b <= n; ++b) {
                out.emplace_back(static_cast<float>(r) / static_cast<float>(n),
                                 static_cast<float>(g) / static_cast<float>(n),
                                 static_cast<float>(b) / static_cast<float>(n));
            }
        }
    }
    return out;
}

// The shaders' fit stays within 0.012 / 255 of the curve, and its inverse is the first float
// that reaches: cel.glsl's linear thresholds decide as the encoded ones did.
TEST(ColorMath, EncodeFitInverseIsTheFirstFloatThatReaches) {
    for (int i = 0; i <= 1000; ++i) {
        const float x = static_cast<float>(i) / 1000.0f;
        EXPECT_NEAR(srgb_encode_fit(x), srgb_encode(glm::vec3(x)).x, 0.012f / 255.0f + 1e-7f) << x;
    }
    for (float e : {0.01f, 0.0404f, 0.125f, 0.2f, 0.25f, 0.375f, 0.6f, 0.85f, 0.999f}) {
        const float x = srgb_encode_fit_inverse(e);
        EXPECT_GE(srgb_encode_fit(x), e) << e;
        EXPECT_LT(srgb_encode_fit(std::nextafter(x, 0.0f)), e) << e;
        EXPECT_NEAR(x, srgb_decode(glm::vec3(e)).x, 1e-4f) << e;
    }
    EXPECT_EQ(srgb_encode_fit_inverse(0.0f), 0.0f);
    EXPECT_GT(srgb_encode_fit_inverse(1.5f), 1.0f) << "out of reach: past every light";
}

TEST(ColorMath, KnownRgbToHsl) {
    // Primaries and secondaries: full saturation, L = 0.5, hue at each sextant start.
    expect_vec_near(rgb_to_hsl({1, 0, 0}), {0.0f, 1.0f, 0.5f}, EPS, "red");
    expect_vec_near(rgb_to_hsl({1, 1, 0}), {1.0f / 6.0f, 1.0f, 0.5f}, EPS, "yellow");
    expect_vec_near(rgb_to_hsl({0, 1, 0}), {2.0f / 6.0f, 1.0f, 0.5f}, EPS, "green");
    expect_vec_near(rgb_to_hsl({0, 1, 1}), {3.0f / 6.0f, 1.0f, 0.5f}, EPS, "cyan");
    expect_vec_near(rgb_to_hsl({0, 0, 1}), {4.0f / 6.0f, 1.0f, 0.5f}, EPS, "blue");
    expect_vec_near(rgb_to_hsl({1, 0, 1}), {5.0f / 6.0f, 1.0f, 0.5f}, EPS, "magenta");
    expect_vec_near(rgb_to_hsl({1, 0.5f, 0}), {1.0f / 12.0f, 1.0f, 0.5f}, EPS, "orange");
    // Greys have C = 0: hue and saturation 0, lightness the grey level.
    expect_vec_near(rgb_to_hsl({0.5f, 0.5f, 0.5f}), {0.0f, 0.0f, 0.5f}, EPS, "grey");
    expect_vec_near(rgb_to_hsl({0.2f, 0.2f, 0.2f}), {0.0f, 0.0f, 0.2f}, EPS, "dark grey");
    expect_vec_near(rgb_to_hsl({0, 0, 0}), {0.0f, 0.0f, 0.0f}, EPS, "black");
    expect_vec_near(rgb_to_hsl({1, 1, 1}), {0.0f, 0.0f, 1.0f}, EPS, "white");
    // L = 0.5 exactly: the denominator 1 - |2L - 1| is 1, S = C.
    expect_vec_near(rgb_to_hsl({0.75f, 0.25f, 0.25f}), {0.0f, 0.5f, 0.5f}, EPS, "L=0.5 S=0.5");
    expect_vec_near(rgb_to_hsl({0.25f, 0.75f, 0.5f}), {5.0f / 12.0f, 0.5f, 0.5f}, EPS,
                    "L=0.5 teal");
    // Either side of L = 0.5 the denominator changes branch.
    expect_vec_near(rgb_to_hsl({1, 0.2f, 0.2f}), {0.0f, 1.0f, 0.6f}, EPS, "L=0.6");
    expect_vec_near(rgb_to_hsl({0.8f, 0, 0}), {0.0f, 1.0f, 0.4f}, EPS, "L=0.4");
    expect_vec_near(rgb_to_hsl({0.6f, 0.4f, 0.4f}), {0.0f, 0.2f, 0.5f}, EPS, "L=0.5 low S");
    // Negative (G - B) wraps into the last sextant.
    expect_vec_near(rgb_to_hsl({1, 0, 0.5f}), {11.0f / 12.0f, 1.0f, 0.5f}, EPS, "rose");
}

TEST(ColorMath, KnownHslToRgb) {
    expect_vec_near(hsl_to_rgb({0, 1, 0.5f}), {1, 0, 0}, EPS, "red");
    expect_vec_near(hsl_to_rgb({1.0f / 3.0f, 1, 0.5f}), {0, 1, 0}, EPS, "green");
    expect_vec_near(hsl_to_rgb({2.0f / 3.0f, 1, 0.5f}), {0, 0, 1}, EPS, "blue");
    expect_vec_near(hsl_to_rgb({0, 0.5f, 0.5f}), {0.75f, 0.25f, 0.25f}, EPS, "L=0.5 S=0.5");
    for (float h : {0.0f, 0.3f, 0.71f, 1.0f}) {
        expect_vec_near(hsl_to_rgb({h, 0, 0.4f}), glm::vec3(0.4f), EPS, "S=0 is grey");
        expect_vec_near(hsl_to_rgb({h, 0.8f, 0}), glm::vec3(0.0f), EPS, "L=0 is black");
        expect_vec_near(hsl_to_rgb({h, 0.8f, 1}), glm::vec3(1.0f), EPS, "L=1 is white");
    }
    // Hue 1 turn is hue 0.
    expect_vec_near(hsl_to_rgb({1, 1, 0.5f}), {1, 0, 0}, EPS, "hue 1 = red");
}

TEST(ColorMath, RgbHslRgbRoundTripWithin1e5OverADenseSweep) {
    std::vector<glm::vec3> samples = rgb_grid(64);
    std::mt19937 rng(1234);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (int i = 0; i < 200000; ++i) {
        samples.emplace_back(u(rng), u(rng), u(rng));
    }
    float worst = 0.0f;
    glm::vec3 worst_at(0.0f);
    for (const glm::vec3& c : samples) {
        const glm::vec3 hsl = rgb_to_hsl(c);
        ASSERT_GE(hsl.x, 0.0f);
        ASSERT_LT(hsl.x, 1.0f);
        ASSERT_GE(hsl.y, 0.0f);
        ASSERT_LE(hsl.y, 1.0f);
        ASSERT_GE(hsl.z, 0.0f);
        ASSERT_LE(hsl.z, 1.0f);
        const glm::vec3 back = hsl_to_rgb(hsl);
        const float err = glm::max(glm::max(std::abs(back.r - c.r), std::abs(back.g - c.g)),
                                   std::abs(back.b - c.b));
        if (err > worst) {
            worst = err;
            worst_at = c;
        }
    }
    EXPECT_LE(worst, 1e-5f) << "at (" << worst_at.r << ", " << worst_at.g << ", " << worst_at.b
                            << ") of " << samples.size() << " samples";
}

TEST(ColorMath, HslRgbHslKeepsHueWhereItIsDefined) {
    for (int hi = 0; hi < 360; ++hi) {
        for (float s : {0.1f, 0.5f, 1.0f}) {
            for (float l : {0.1f, 0.5f, 0.9f}) {
                const float h = static_cast<float>(hi) / 360.0f;
                const glm::vec3 back = rgb_to_hsl(hsl_to_rgb({h, s, l}));
                const float dh = std::abs(back.x - h);
                EXPECT_LT(std::min(dh, 1.0f - dh), 1e-5f) << "h " << h << " s " << s << " l " << l;
                EXPECT_NEAR(back.y, s, 1e-5f);
                EXPECT_NEAR(back.z, l, 1e-5f);
            }
        }
    }
}

TEST(ColorMath, QuantizeYieldsAtMostShadesPlusOneLevelsAtMultiplesOfOneOverShades) {
    for (int n = 1; n <= 16; ++n) {
        std::set<float> levels;
        for (int i = 0; i <= 100000; ++i) {
            const float c = static_cast<float>(i) / 100000.0f;
            const float q = quantize(c, n);
            levels.insert(q);
            // eq. 3 rounds to the nearest level: never more than half a step away.
            ASSERT_LE(std::abs(q - c), 0.5f / static_cast<float>(n) + 1e-6f) << "n " << n;
        }
        EXPECT_EQ(levels.size(), static_cast<std::size_t>(n + 1)) << "n " << n;
        for (float q : levels) {
            const float k = q * static_cast<float>(n);
            EXPECT_NEAR(k, std::round(k), 1e-5f) << "level " << q << " is not k / " << n;
        }
        EXPECT_EQ(*levels.begin(), 0.0f);
        EXPECT_EQ(*levels.rbegin(), 1.0f);
    }
}

TEST(ColorMath, QuantizeIsIdempotentMonotoneAndClamps) {
    for (int n = 1; n <= 16; ++n) {
        float previous = 0.0f;
        for (int i = -1000; i <= 11000; ++i) {
            const float c = static_cast<float>(i) / 10000.0f;
            const float q = quantize(c, n);
            ASSERT_EQ(quantize(q, n), q) << "n " << n << " c " << c;
            ASSERT_GE(q, previous) << "n " << n << " c " << c;
            ASSERT_GE(q, 0.0f);
            ASSERT_LE(q, 1.0f);
            previous = q;
        }
    }
    // floor(x + 0.5): halfway rounds up.
    EXPECT_EQ(quantize(0.125f, 4), 0.25f);
    EXPECT_EQ(quantize(0.124f, 4), 0.0f);
    EXPECT_EQ(quantize(0.5f, 1), 1.0f);
    EXPECT_EQ(quantize(glm::vec3(0.3f, 0.62f, 0.9f), 4), glm::vec3(0.25f, 0.5f, 1.0f));
}

TEST(ColorMath, CelRgbAndCelHslStayOnTheirLevelsAndAreIdempotent) {
    const std::vector<glm::vec3> grid = rgb_grid(40);
    for (int n : {1, 2, 3, 4, 7, 16}) {
        std::set<int> lightness_levels;
        std::set<int> saturation_levels;
        for (const glm::vec3& c : grid) {
            const glm::vec3 rgb = cel_rgb(c, c, n, 0.0f);
            for (int i = 0; i < 3; ++i) {
                const float k = rgb[i] * static_cast<float>(n);
                ASSERT_NEAR(k, std::round(k), 1e-5f);
            }
            ASSERT_EQ(cel_rgb(rgb, rgb, n, 0.0f), rgb);

            for (float floor : {0.0f, 0.12f}) {
                const glm::vec3 hsl_out = cel_hsl(c, n, floor);
                const glm::vec3 again = cel_hsl(hsl_out, n, floor);
                // The default floor 0.12 rounds down to 0 for n <= 4, so it is its own level.
                if (floor == 0.0f || quantize(floor, n) <= floor) {
                    expect_vec_near(again, hsl_out, 1e-5f, "cel_hsl twice");
                }
            }
            const glm::vec3 hsl = rgb_to_hsl(cel_hsl(c, n, 0.0f));
            lightness_levels.insert(static_cast<int>(std::lround(hsl.z * 1e4f)));
            if (hsl.z > 1e-4f && hsl.z < 1.0f - 1e-4f) {
                saturation_levels.insert(static_cast<int>(std::lround(hsl.y * 1e4f)));
            }
        }
        EXPECT_LE(lightness_levels.size(), static_cast<std::size_t>(n + 1)) << "n " << n;
        EXPECT_LE(saturation_levels.size(), static_cast<std::size_t>(n + 1)) << "n " << n;
    }
}

TEST(ColorMath, CelHslKeepsHue) {
    for (const glm::vec3& c : rgb_grid(32)) {
        const glm::vec3 in = rgb_to_hsl(c);
        const glm::vec3 out_rgb = cel_hsl(c, 4, 0.12f);
        const glm::vec3 out = rgb_to_hsl(out_rgb);
        const float chroma = glm::max(glm::max(out_rgb.r, out_rgb.g), out_rgb.b) -
                             glm::min(glm::min(out_rgb.r, out_rgb.g), out_rgb.b);
        if (chroma > 0.01f) {
            const float dh = std::abs(out.x - in.x);
            EXPECT_LT(std::min(dh, 1.0f - dh), 1e-5f);
        }
    }
}

TEST(ColorMath, DarkFloor) {
    // cel-rgb: black lit colour falls to dark_floor times the base colour, hue kept.
    const glm::vec3 base(1.0f, 0.5f, 0.25f);
    expect_vec_near(cel_rgb(glm::vec3(0.0f), base, 4, 0.12f), 0.12f * base, EPS, "rgb floor");
    expect_vec_near(cel_rgb(glm::vec3(0.0f), base, 4, 0.0f), glm::vec3(0.0f), EPS, "no floor");
    // Lit parts above the floor are plain eq. 3.
    expect_vec_near(cel_rgb({0.8f, 0.4f, 0.3f}, base, 4, 0.12f), {0.75f, 0.5f, 0.25f}, EPS,
                    "rgb above floor");
    // cel-hsl: lightness never below the floor, hue and (quantized) saturation kept.
    const glm::vec3 dark_red = cel_hsl({0.05f, 0.0f, 0.0f}, 4, 0.12f);
    expect_vec_near(rgb_to_hsl(dark_red), {0.0f, 1.0f, 0.12f}, 1e-5f, "hsl floor, red");
    expect_vec_near(cel_hsl(glm::vec3(0.0f), 4, 0.12f), glm::vec3(0.12f), EPS, "black to floor");
    expect_vec_near(cel_hsl(glm::vec3(0.0f), 4, 0.0f), glm::vec3(0.0f), EPS, "black, no floor");
    expect_vec_near(cel_hsl(glm::vec3(0.6f), 4, 0.12f), glm::vec3(0.5f), EPS, "bright unchanged");
    // Over the cube: outputs are never darker than the floor.
    for (const glm::vec3& c : rgb_grid(24)) {
        const glm::vec3 rgb = cel_rgb(c, c, 4, 0.12f);
        for (int i = 0; i < 3; ++i) {
            ASSERT_GE(rgb[i], 0.12f * c[i] - EPS);
        }
        ASSERT_GE(rgb_to_hsl(cel_hsl(c, 4, 0.12f)).z, 0.12f - 1e-5f);
    }
}

TEST(ColorMath, BandsSelectByThresholdAndMultiplyTheBaseColour) {
    const glm::vec4 t(0.25f, 0.6f, 0.9f, 1.0f);
    EXPECT_EQ(band_index(0.0f, t, 4), 0);
    EXPECT_EQ(band_index(0.2499f, t, 4), 0);
    EXPECT_EQ(band_index(0.25f, t, 4), 1);
    EXPECT_EQ(band_index(0.6f, t, 4), 2);
    EXPECT_EQ(band_index(0.95f, t, 4), 3);
    EXPECT_EQ(band_index(1.0f, t, 4), 3);
    EXPECT_EQ(band_index(0.95f, t, 3), 2) << "the last band has no upper end";
    EXPECT_EQ(band_index(0.95f, t, 2), 1);
    EXPECT_EQ(band_index(0.95f, t, 1), 0);
    const glm::vec4 colors[4] = {
        {0.2f, 0.3f, 0.4f, 1}, {0.5f, 0.5f, 0.5f, 1}, {1, 0.9f, 0.8f, 1}, {1, 1, 1, 1}};
    expect_vec_near(cel_bands({0.5f, 1.0f, 0.8f}, 0.1f, t, colors, 4), {0.1f, 0.3f, 0.32f}, EPS,
                    "band 0");
    expect_vec_near(cel_bands({0.5f, 1.0f, 0.8f}, 0.7f, t, colors, 4), {0.5f, 0.9f, 0.64f}, EPS,
                    "band 2");
    EXPECT_NEAR(band_intensity(glm::vec3(1.0f)), 1.0f, EPS);
    EXPECT_NEAR(band_intensity(glm::vec3(0.0f)), 0.0f, EPS);
    EXPECT_NEAR(band_intensity(glm::vec3(0.2f)), srgb_encode(glm::vec3(0.2f)).x, EPS);
    EXPECT_NEAR(band_intensity({0.0f, 1.0f, 0.0f}), srgb_encode(glm::vec3(LUMA.g)).x, EPS);
}

TEST(ColorMath, SrgbTransferFunctions) {
    EXPECT_NEAR(srgb_encode(glm::vec3(0.5f)).x, 0.735357f, 1e-5f);
    EXPECT_NEAR(srgb_decode(glm::vec3(0.5f)).x, 0.214041f, 1e-5f);
    EXPECT_EQ(srgb_encode(glm::vec3(-1.0f)), glm::vec3(0.0f));
    // 1.055 - 0.055 is one float ulp below 1: close enough, and the GPU computes the same.
    expect_vec_near(srgb_encode(glm::vec3(2.0f)), glm::vec3(1.0f), 1e-6f, "clamped above");
    for (int i = 0; i <= 1000; ++i) {
        const float x = static_cast<float>(i) / 1000.0f;
        EXPECT_NEAR(srgb_decode(srgb_encode(glm::vec3(x))).x, x, 2e-6f + 1e-5f * x);
    }
    // The two pieces meet at the linear-segment threshold.
    EXPECT_NEAR(srgb_encode(glm::vec3(0.0031308f)).x, srgb_encode(glm::vec3(0.0031309f)).x, 1e-5f);
}

} // namespace
