// Properties the hatching shader relies on, on freshly generated TAMs of every style and order.
#include "tam_checks.hpp"

#include <ink/tam/tam.hpp>

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <tuple>

namespace ink::tam {
namespace {

// 6 tones x 3 levels (32, 64, 128 px), 300 candidates: the default shape, smaller and faster.
TamParams test_params(Style style, Order order, std::uint64_t seed = 7) {
    TamParams p;
    p.style = style;
    p.order = order;
    p.size = 128;
    p.levels = 3;
    p.candidates = 300;
    p.seed = seed;
    return p;
}

// Generated once per (style, order) and shared by the tests of this file.
const Tam& generated(Style style, Order order) {
    static std::map<std::pair<Style, Order>, Tam> cache;
    auto it = cache.find({style, order});
    if (it == cache.end()) {
        auto tam = generate_tam(test_params(style, order));
        EXPECT_TRUE(tam.ok()) << tam.error().message;
        it = cache.emplace(std::make_pair(style, order), std::move(tam).value()).first;
    }
    return it->second;
}

void check_tone_nesting(const Tam& t) {
    for (int l = 0; l < t.params.levels; ++l) {
        for (int k = 0; k + 1 < t.params.tones; ++k) {
            EXPECT_EQ(test::tone_nesting_violations(t.image(k, l), t.image(k + 1, l)), 0)
                << "tone " << k << " level " << l;
        }
    }
}

void check_resolution_nesting(const Tam& t) {
    for (int l = 0; l + 1 < t.params.levels; ++l) {
        for (int k = 0; k < t.params.tones; ++k) {
            EXPECT_LE(test::resolution_nesting_excess(t.image(k, l), t.image(k, l + 1),
                                                      test::NEST_RADIUS),
                      test::NEST_TOLERANCE)
                << "tone " << k << " level " << l;
        }
    }
}

void check_stroke_sets(const Tam& t) {
    auto set = [&](int k, int l) {
        return t.stroke_sets[static_cast<std::size_t>(l * t.params.tones + k)];
    };
    for (int l = 0; l < t.params.levels; ++l) {
        for (int k = 0; k < t.params.tones; ++k) {
            const auto s = set(k, l);
            ASSERT_TRUE(std::is_sorted(s.begin(), s.end()));
            EXPECT_EQ(static_cast<int>(s.size()), t.image(k, l).strokes);
            if (k + 1 < t.params.tones) {
                const auto d = set(k + 1, l);
                EXPECT_TRUE(std::includes(d.begin(), d.end(), s.begin(), s.end()));
            }
            if (l + 1 < t.params.levels) {
                const auto f = set(k, l + 1);
                EXPECT_TRUE(std::includes(f.begin(), f.end(), s.begin(), s.end()));
            }
        }
    }
}

void check_tones(const Tam& t) {
    for (int l = 0; l < t.params.levels; ++l) {
        for (int k = 0; k < t.params.tones; ++k) {
            const TamImage& img = t.image(k, l);
            EXPECT_DOUBLE_EQ(img.measured, mean_tone(img.pixels));
            EXPECT_NEAR(img.measured, img.target, 0.015) << "tone " << k << " level " << l;
            if (k > 0) {
                EXPECT_GT(img.measured, t.image(k - 1, l).measured) << "tone " << k;
            }
        }
    }
}

// A torus rendering: moving every stroke by half the texture across and a quarter down gives
// the same image moved by as many pixels, so strokes leaving an edge re-enter on the opposite
// one and no edge is special.
void check_tiling(const Tam& t) {
    for (const TamImage& img : t.images) {
        const auto& ids =
            t.stroke_sets[static_cast<std::size_t>(img.level * t.params.tones + img.tone)];
        const auto shifted = test::render_shifted(t, ids, img.size, 0.5f, 0.25f);
        const int n = img.size;
        int worst = 0;
        for (int y = 0; y < n; ++y) {
            for (int x = 0; x < n; ++x) {
                const int moved =
                    shifted[static_cast<std::size_t>(((y + n / 4) % n) * n + (x + n / 2) % n)];
                worst = std::max(worst,
                                 std::abs(moved - img.pixels[static_cast<std::size_t>(y * n + x)]));
            }
        }
        EXPECT_LE(worst, 1) << "tone " << img.tone << " level " << img.level;
        // The edge really is crossed: some stroke has ink in both the first and last column.
        if (img.tone == t.params.tones - 1) {
            int both = 0;
            for (int y = 0; y < n; ++y) {
                both += test::ink_at(img, 0, y) > 0.3 && test::ink_at(img, n - 1, y) > 0.3;
            }
            EXPECT_GT(both, 0);
        }
    }
}

void check_uniformity(const Tam& t) {
    for (const TamImage& img : t.images) {
        EXPECT_DOUBLE_EQ(img.uniformity, block_uniformity(img.pixels, img.size));
        EXPECT_GT(img.uniformity, 0.0);
        EXPECT_LT(img.uniformity, 0.25);
    }
}

using Case = std::tuple<Style, Order>;

class TamProperties : public ::testing::TestWithParam<Case> {};

// One generation per style and order (each test runs in its own process under ctest), then
// every property the hatching shader relies on.
TEST_P(TamProperties, HoldsNestingTonesTilingAndUniformity) {
    const Tam& t = generated(std::get<0>(GetParam()), std::get<1>(GetParam()));
    {
        SCOPED_TRACE("lighter tone ink is a subset of darker, pixel for pixel");
        check_tone_nesting(t);
    }
    {
        SCOPED_TRACE("coarse ink is in the next finer level within the anti-aliasing tolerance");
        check_resolution_nesting(t);
    }
    {
        SCOPED_TRACE("stroke sets nest in tone and resolution");
        check_stroke_sets(t);
    }
    {
        SCOPED_TRACE("mean tones increase strictly and hit their targets");
        check_tones(t);
    }
    {
        SCOPED_TRACE("images tile across left-right and top-bottom edges");
        check_tiling(t);
    }
    {
        SCOPED_TRACE("uniformity is reported per image");
        check_uniformity(t);
    }
}

INSTANTIATE_TEST_SUITE_P(AllStyles, TamProperties,
                         ::testing::Combine(::testing::Values(Style::Hatch, Style::Crosshatch,
                                                              Style::Stipple, Style::Splotch),
                                            ::testing::Values(Order::Forward, Order::Reverse)),
                         [](const ::testing::TestParamInfo<Case>& param_info) {
                             return std::string(to_string(std::get<0>(param_info.param))) + "_" +
                                    std::string(to_string(std::get<1>(param_info.param)));
                         });

// The nesting check can fail: the finer level of another seed is not a superset.
TEST(TamPropertiesControl, NestingCheckRejectsUnrelatedLevels) {
    auto a = generate_tam(test_params(Style::Hatch, Order::Forward, 1));
    auto b = generate_tam(test_params(Style::Hatch, Order::Forward, 2));
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_GT(test::resolution_nesting_excess(a->image(0, 0), b->image(0, 1), test::NEST_RADIUS),
              0.5);
    EXPECT_GT(test::tone_nesting_violations(a->image(2, 1), b->image(3, 1)), 0);
}

// The pyramid fitness spreads strokes more evenly than the same generator scoring on the
// image alone (the paper's TAMs), on the mean 8x8-block uniformity over all images.
TEST(TamUniformity, PyramidFitnessBeatsNoPyramidVariant) {
    for (Style style : {Style::Hatch, Style::Crosshatch, Style::Stipple}) {
        double with = 0.0;
        double without = 0.0;
        for (std::uint64_t seed : {1u, 2u}) {
            TamParams p = test_params(style, Order::Forward, seed);
            auto a = generate_tam(p);
            p.pyramid = false;
            auto b = generate_tam(p);
            ASSERT_TRUE(a.ok() && b.ok());
            with += a->mean_uniformity();
            without += b->mean_uniformity();
        }
        EXPECT_LT(with, 0.9 * without) << to_string(style);
    }
}

TEST(TamDeterminism, SameSeedSameImagesWhateverTheThreadCount) {
    TamParams p = test_params(Style::Crosshatch, Order::Forward, 11);
    p.threads = 1;
    auto a = generate_tam(p);
    p.threads = 3;
    auto b = generate_tam(p);
    p.seed = 12;
    auto c = generate_tam(p);
    ASSERT_TRUE(a.ok() && b.ok() && c.ok());
    ASSERT_EQ(a->images.size(), b->images.size());
    bool any_different = false;
    for (std::size_t i = 0; i < a->images.size(); ++i) {
        EXPECT_EQ(a->images[i].pixels, b->images[i].pixels);
        any_different = any_different || a->images[i].pixels != c->images[i].pixels;
    }
    EXPECT_TRUE(any_different);
}

TEST(TamParamsValidation, RejectsOutOfRangeValuesWithTheParameterName) {
    TamParams p;
    p.size = 300;
    EXPECT_NE(validate(p).error().message.find("size"), std::string::npos);
    p = {};
    p.levels = 7;
    EXPECT_NE(validate(p).error().message.find("levels"), std::string::npos);
    p = {};
    p.tones = 0;
    EXPECT_NE(validate(p).error().message.find("tones"), std::string::npos);
    p = {};
    p.candidates = 0;
    EXPECT_NE(validate(p).error().message.find("candidates"), std::string::npos);
    p = {};
    p.targets = {0.5, 0.4, 0.6, 0.7, 0.8, 0.9};
    EXPECT_NE(validate(p).error().message.find("targets"), std::string::npos);
    p = {};
    EXPECT_TRUE(validate(p).ok());
    p.size = 1024;
    p.levels = 8;
    EXPECT_TRUE(validate(p).ok());
    p = {};
    p.size = 12;
    EXPECT_FALSE(generate_tam(p).ok());
}

TEST(TamParamsValidation, DefaultTargetsAreEvenlySpacedToPointEight) {
    const auto t = default_targets(6);
    ASSERT_EQ(t.size(), 6u);
    EXPECT_NEAR(t.front(), 0.8 / 6, 1e-12);
    EXPECT_NEAR(t.back(), 0.8, 1e-12);
}

} // namespace
} // namespace ink::tam
