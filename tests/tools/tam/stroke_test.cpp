// Rasteriser, random numbers and the incremental pyramid/deficit bookkeeping.
#include "canvas.hpp"

#include <ink/tam/rng.hpp>
#include <ink/tam/stroke.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace ink::tam {
namespace {

std::vector<float> draw(const Stroke& s, int size) {
    std::vector<float> ink(static_cast<std::size_t>(size * size), 0.0f);
    for_each_pixel(s, size, [&](std::uint32_t i, float a) {
        EXPECT_EQ(ink[i], 0.0f) << "pixel visited twice";
        ink[i] = a;
    });
    return ink;
}

Stroke line(float x, float y, float angle, float length, float width) {
    Stroke s;
    s.x = x;
    s.y = y;
    s.angle = angle;
    s.length = length;
    s.width = width;
    return s;
}

TEST(Stroke, LineInkMatchesItsArea) {
    for (float angle : {0.0f, 0.3f, 1.2f, 1.5707964f, 2.5f}) {
        const Stroke s = line(0.5f, 0.5f, angle, 0.5f, 1.5f);
        double sum = 0.0;
        for (float a : draw(s, 128)) {
            sum += a;
        }
        // Length 64 px x width 1.5 px plus two round caps.
        const double expected = 64.0 * 1.5 + std::numbers::pi * 0.75 * 0.75;
        EXPECT_NEAR(sum, expected, 0.04 * expected) << "angle " << angle;
    }
}

TEST(Stroke, StrokesWrapAcrossEveryEdge) {
    const int n = 64;
    // Horizontal line centred on the left edge: half of it lies past x = 0.
    const auto h = draw(line(0.0f, 0.5f, 0.0f, 0.5f, 2.0f), n);
    const int row = n / 2;
    EXPECT_GT(h[static_cast<std::size_t>(row * n + 0)], 0.9f);
    EXPECT_GT(h[static_cast<std::size_t>(row * n + n - 1)], 0.9f);
    EXPECT_GT(h[static_cast<std::size_t>(row * n + n - 10)], 0.9f);
    EXPECT_EQ(h[static_cast<std::size_t>(row * n + n / 2)], 0.0f);
    // Vertical line across the top edge.
    const auto v = draw(line(0.25f, 0.02f, std::numbers::pi_v<float> / 2, 0.4f, 2.0f), n);
    const int col = n / 4;
    EXPECT_GT(v[static_cast<std::size_t>(0 * n + col)], 0.9f);
    EXPECT_GT(v[static_cast<std::size_t>((n - 1) * n + col)], 0.9f);
}

TEST(Stroke, ShiftingByWholePixelsShiftsTheImage) {
    const int n = 32;
    Stroke s = line(0.9f, 0.95f, 0.4f, 0.5f, 1.3f);
    s.taper = 0.5f;
    const auto a = draw(s, n);
    s.x += 0.25f;
    s.y -= 0.5f;
    const auto b = draw(s, n);
    for (int y = 0; y < n; ++y) {
        for (int x = 0; x < n; ++x) {
            EXPECT_NEAR(b[static_cast<std::size_t>(((y + n - n / 2) % n) * n + (x + n / 4) % n)],
                        a[static_cast<std::size_t>(y * n + x)], 1e-4f);
        }
    }
}

TEST(Stroke, TaperNarrowsTheEnds) {
    Stroke s = line(0.5f, 0.5f, 0.0f, 0.5f, 2.0f);
    const auto full = draw(s, 128);
    s.taper = 0.7f;
    const auto tapered = draw(s, 128);
    double sf = 0.0, st = 0.0;
    for (std::size_t i = 0; i < full.size(); ++i) {
        sf += full[i];
        st += tapered[i];
    }
    EXPECT_LT(st, 0.85 * sf);
    // The middle keeps its width.
    EXPECT_NEAR(tapered[64 * 128 + 64], full[64 * 128 + 64], 0.01f);
}

TEST(Stroke, DotsAndBlobsHaveTheirArea) {
    Stroke dot;
    dot.shape = Shape::Dot;
    dot.x = 0.3f;
    dot.y = 0.7f;
    dot.width = 3.0f;
    double sum = 0.0;
    for (float a : draw(dot, 64)) {
        sum += a;
    }
    EXPECT_NEAR(sum, std::numbers::pi * 1.5 * 1.5, 0.6);

    Stroke blob;
    blob.shape = Shape::Blob;
    blob.scaling = WidthScaling::Texture;
    blob.x = 0.5f;
    blob.y = 0.5f;
    blob.length = 0.25f;
    blob.width = 0.125f;
    blob.ink = 0.5f;
    // Integral of ink (1 - r^2)^2 over an ellipse: ink * pi * a * b / 3.
    const double expected = 0.5 * std::numbers::pi * 16.0 * 8.0 / 3.0;
    sum = 0.0;
    for (float a : draw(blob, 128)) {
        sum += a;
        EXPECT_LE(a, 0.5f);
    }
    EXPECT_NEAR(sum, expected, 0.02 * expected);
}

TEST(Stroke, MaxPixelsBoundsEveryShape) {
    Rng r(9);
    for (int i = 0; i < 3000; ++i) {
        Stroke s;
        s.shape = static_cast<Shape>(i % 3);
        s.scaling = s.shape == Shape::Blob ? WidthScaling::Texture : WidthScaling::Pixels;
        s.x = static_cast<float>(r.uniform());
        s.y = static_cast<float>(r.uniform());
        s.angle = static_cast<float>(r.uniform(-4.0, 4.0));
        s.length = static_cast<float>(r.uniform(0.0, 0.8));
        s.width = s.shape == Shape::Blob ? static_cast<float>(r.uniform(0.02, 0.2))
                                         : static_cast<float>(r.uniform(0.5, 4.0));
        s.taper = static_cast<float>(r.uniform(0.0, 0.9));
        for (int size : {8, 32, 256}) {
            std::size_t visited = 0;
            for_each_pixel(s, size, [&](std::uint32_t, float) { ++visited; });
            ASSERT_LE(visited, max_pixels(s, size)) << "shape " << i % 3 << " size " << size;
        }
    }
}

TEST(Rng, SequenceIsFixedAcrossPlatforms) {
    // xoshiro256** seeded by splitmix64(0): golden values keep the PNGs reproducible.
    std::uint64_t sm = 0;
    EXPECT_EQ(splitmix64(sm), 0xe220a8397b1dcdafull);
    // The first outputs of the reference xoshiro256** from that seeding (worked out apart from
    // this code).
    Rng r(0);
    EXPECT_EQ(r.next_u64(), 0x99ec5f36cb75f2b4ull);
    EXPECT_EQ(r.next_u64(), 0xbf6e1f784956452aull);
    EXPECT_EQ(r.next_u64(), 0x1a5f849d4933e6e0ull);
    for (int i = 0; i < 1000; ++i) {
        const double u = r.uniform();
        EXPECT_GE(u, 0.0);
        EXPECT_LT(u, 1.0);
        EXPECT_LT(r.below(7), 7u);
    }
}

TEST(Canvas, IncrementalDeficitsMatchARebuild) {
    for (bool pyramid : {true, false}) {
        detail::Canvas c(64, pyramid, 3);
        c.set_target(0.45);
        Rng r(5);
        for (int i = 0; i < 150; ++i) {
            Stroke s = line(static_cast<float>(r.uniform()), static_cast<float>(r.uniform()),
                            static_cast<float>(r.uniform(0.0, 3.0)), 0.3f, 1.5f);
            s.ink = 0.9f;
            c.add(s);
        }
        std::vector<std::vector<float>> incremental;
        for (int k = 0; k < 3; ++k) {
            const int n = (64 >> k) * (64 >> k);
            incremental.emplace_back(c.deficit(k), c.deficit(k) + n);
        }
        const double tone = c.tone();
        c.set_target(0.45); // rebuilds from the images
        EXPECT_NEAR(c.tone(), tone, 1e-12);
        for (int k = 0; k < 3; ++k) {
            const int n = (64 >> k) * (64 >> k);
            for (int i = 0; i < n; ++i) {
                ASSERT_NEAR(incremental[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)],
                            c.deficit(k)[i], 1e-5f);
            }
        }
        // The pyramid is the box average of the image.
        double mean = 0.0;
        for (int i = 0; i < 64 * 64; ++i) {
            mean += c.paper(0)[i];
        }
        double coarse = 0.0;
        for (int i = 0; i < 16 * 16; ++i) {
            coarse += c.paper(2)[i];
        }
        EXPECT_NEAR(mean / (64 * 64), coarse / (16 * 16), 1e-5);
        EXPECT_NEAR(1.0 - mean / (64 * 64), tone, 1e-5);
    }
}

TEST(Canvas, DeficitIsLowerWhereThereIsMoreInk) {
    detail::Canvas c(32, true, 1);
    c.set_target(0.5);
    for (int i = 0; i < 6; ++i) {
        c.add(line(0.25f, 0.05f + 0.03f * static_cast<float>(i), 0.0f, 0.4f, 1.5f));
    }
    EXPECT_LT(c.deficit(0)[4 * 32 + 8], c.deficit(0)[24 * 32 + 24]);
}

} // namespace
} // namespace ink::tam
