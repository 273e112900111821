// The engine's default TAMs under assets/tams/<style>/.
#include "tam_checks.hpp"

#include <ink/tam/tam.hpp>

#include <gtest/gtest.h>

#include <string>

namespace ink::tam {
namespace {

// The engine's committed default TAMs: produced by the committed command line in
// assets/tams/README.md, and with every property the shader relies on.
class DefaultTam : public ::testing::TestWithParam<Style> {};

TEST_P(DefaultTam, LoadsAndKeepsNestingTonesAndTiling) {
    auto tam = load_default_tam(GetParam());
    ASSERT_TRUE(tam.ok()) << tam.error().message;
    const TamParams& p = tam->params;
    EXPECT_EQ(p.tones, 6);
    EXPECT_EQ(p.levels, 4);
    EXPECT_EQ(p.size, 256);
    EXPECT_EQ(p.candidates, 1000);
    EXPECT_EQ(p.style, GetParam());
    for (int l = 0; l < p.levels; ++l) {
        EXPECT_EQ(tam->image(0, l).size, 32 << l);
        for (int k = 0; k < p.tones; ++k) {
            const TamImage& img = tam->image(k, l);
            EXPECT_NEAR(img.measured, img.target, 0.015);
            if (k > 0) {
                EXPECT_GT(img.measured, tam->image(k - 1, l).measured);
                EXPECT_EQ(test::tone_nesting_violations(tam->image(k - 1, l), img), 0);
            }
            if (l + 1 < p.levels) {
                EXPECT_LE(
                    test::resolution_nesting_excess(img, tam->image(k, l + 1), test::NEST_RADIUS),
                    test::NEST_TOLERANCE);
            }
        }
    }
}

TEST_P(DefaultTam, IsReproducedByTheGeneratorByteForByte) {
    auto committed = load_default_tam(GetParam());
    ASSERT_TRUE(committed.ok()) << committed.error().message;
    TamParams p = committed->params;
    p.targets.clear();
    auto fresh = generate_tam(p);
    ASSERT_TRUE(fresh.ok());
    ASSERT_EQ(fresh->images.size(), committed->images.size());
    for (std::size_t i = 0; i < fresh->images.size(); ++i) {
        EXPECT_EQ(fresh->images[i].pixels, committed->images[i].pixels) << "image " << i;
    }
}

INSTANTIATE_TEST_SUITE_P(Styles, DefaultTam,
                         ::testing::Values(Style::Hatch, Style::Crosshatch, Style::Stipple,
                                           Style::Splotch),
                         [](const ::testing::TestParamInfo<Style>& param_info) {
                             return std::string(to_string(param_info.param));
                         });

} // namespace
} // namespace ink::tam
