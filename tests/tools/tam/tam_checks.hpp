#pragma once
// Property checks on TAM images, written independently of the generator so a generator bug
// cannot hide behind a shared helper. Ink is 1 - grey / 255.

#include <ink/tam/tam.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace ink::tam::test {

/// Resolution-nesting tolerance (docs/tam.md): a coarse pixel's ink may exceed the largest
/// paired ink in its 2x2 child block, dilated by NEST_RADIUS fine pixels, by NEST_TOLERANCE.
constexpr int NEST_RADIUS = 1;
constexpr double NEST_TOLERANCE = 0.03;

inline double ink_at(const TamImage& img, int x, int y) {
    const int m = img.size - 1;
    return 1.0 - img.pixels[static_cast<std::size_t>((y & m) * img.size + (x & m))] / 255.0;
}

/// Pixels where the lighter image has more ink than the darker one (must be 0: exact nesting).
inline int tone_nesting_violations(const TamImage& lighter, const TamImage& darker) {
    int bad = 0;
    for (std::size_t i = 0; i < lighter.pixels.size(); ++i) {
        bad += lighter.pixels[i] < darker.pixels[i] ? 1 : 0;
    }
    return bad;
}

/// Fine ink as an anti-aliased line leaves it: a one-pixel line between two pixel centres puts
/// half its ink in each, so a pixel counts with its darkest 4-neighbour (capped at 1).
inline double paired_ink(const TamImage& fine, int x, int y) {
    const double n = std::max(std::max(ink_at(fine, x - 1, y), ink_at(fine, x + 1, y)),
                              std::max(ink_at(fine, x, y - 1), ink_at(fine, x, y + 1)));
    return std::min(1.0, ink_at(fine, x, y) + n);
}

/// Largest amount by which a coarse pixel's ink exceeds the finer level's paired ink within
/// its 2x2 child block dilated by `radius` fine pixels (<= 0 when nested).
inline double resolution_nesting_excess(const TamImage& coarse, const TamImage& fine, int radius) {
    double worst = -1.0;
    for (int y = 0; y < coarse.size; ++y) {
        for (int x = 0; x < coarse.size; ++x) {
            double best = 0.0;
            for (int fy = 2 * y - radius; fy <= 2 * y + 1 + radius; ++fy) {
                for (int fx = 2 * x - radius; fx <= 2 * x + 1 + radius; ++fx) {
                    best = std::max(best, paired_ink(fine, fx, fy));
                }
            }
            worst = std::max(worst, ink_at(coarse, x, y) - best);
        }
    }
    return worst;
}

/// Renders a stroke set at `size` with every stroke moved by (dx, dy) texture units; grey as in
/// a TAM image. Used to check that images are renderings on a torus (they tile).
inline std::vector<std::uint8_t> render_shifted(const Tam& tam,
                                                const std::vector<std::uint32_t>& ids, int size,
                                                float dx, float dy) {
    std::vector<float> paper(static_cast<std::size_t>(size * size), 1.0f);
    for (std::uint32_t id : ids) {
        Stroke s = tam.strokes[id];
        s.x += dx;
        s.y += dy;
        for_each_pixel(s, size, [&](std::uint32_t i, float a) { paper[i] *= 1.0f - a; });
    }
    std::vector<std::uint8_t> grey(paper.size());
    for (std::size_t i = 0; i < paper.size(); ++i) {
        grey[i] = grey_of(1.0 - paper[i]);
    }
    return grey;
}

} // namespace ink::tam::test
