#pragma once
// One stroke of a TAM and its rasteriser. A stroke lives in texture space ([0,1)^2 on a torus),
// so the same stroke can be drawn at every resolution level and wraps across the edges.

#include <ink/tam/style.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace ink::tam {

/// A stroke in texture space; drawn by for_each_pixel() at any power-of-two size.
struct Stroke {
    float x = 0.0f;            ///< centre, texture units in [0, 1)
    float y = 0.0f;            ///< centre, texture units in [0, 1)
    float angle = 0.0f;        ///< direction of the segment or the blob's major axis, radians
    float length = 0.0f;       ///< segment length or blob major diameter, texture units
    float width = 1.0f;        ///< line width, dot diameter or blob minor diameter (see scaling)
    float taper = 0.0f;        ///< pressure taper: the ends are (1 - taper) as wide as the middle
    float ink = 1.0f;          ///< peak ink coverage in (0, 1]
    Shape shape = Shape::Line; ///< primitive
    WidthScaling scaling = WidthScaling::Pixels; ///< what `width` is measured in
    std::uint8_t family = 0;                     ///< 0 = main direction, 1 = cross-hatch
};

/// Ink of a box-filtered band of width w at distance d from its centre line (exact in 1D).
inline float band_coverage(float d, float w) {
    const float half = 0.5f * w;
    // min/max rather than clamp: compiles to branch-free minss/maxss in the hot loop.
    return std::min(std::max(std::min(d + 0.5f, half) - std::max(d - 0.5f, -half), 0.0f), 1.0f);
}

/// Four float lanes (GCC/Clang vector extension: SSE on x86-64, NEON on ARM).
using V4 = float __attribute__((vector_size(16)));

/// Lane-wise minimum.
inline V4 v4_min(V4 a, V4 b) {
    return a < b ? a : b;
}
/// Lane-wise maximum.
inline V4 v4_max(V4 a, V4 b) {
    return a > b ? a : b;
}
/// Lane-wise absolute value.
inline V4 v4_abs(V4 a) {
    return v4_max(a, -a);
}

/// floor() as an int without a libm call (|x| well below 2^31).
inline int floor_int(float x) {
    const int i = static_cast<int>(x);
    return i - static_cast<int>(x < static_cast<float>(i));
}

/// Upper bound on the number of pixels for_each_pixel() visits for a stroke at `size`.
inline std::size_t max_pixels(const Stroke& s, int size) {
    const float fs = static_cast<float>(size);
    const float w = s.scaling == WidthScaling::Pixels ? s.width : s.width * fs;
    const float len =
        s.shape == Shape::Blob && s.scaling == WidthScaling::Pixels ? s.length : s.length * fs;
    const float extent = std::max(len, w) + w + 4.0f;
    if (s.shape == Shape::Line) {
        // Columns along the major axis times the fixed rows per column (band <= reach * sqrt 2).
        return static_cast<std::size_t>(extent) * static_cast<std::size_t>(1.5f * w + 4.0f);
    }
    return static_cast<std::size_t>(extent) * static_cast<std::size_t>(extent);
}

/// Calls f(index, ink) for every pixel the stroke touches in a size x size tileable image
/// (size a power of two); index = y * size + x after wrapping. Ink may be 0 on a line's outer
/// rows. Each pixel is visited once as long as the stroke is shorter than the image.
template <class F>
void for_each_pixel(const Stroke& s, int size, F&& f) {
    const float fs = static_cast<float>(size);
    const int mask = size - 1;
    const float cx = s.x * fs;
    const float cy = s.y * fs;
    const float w = s.scaling == WidthScaling::Pixels ? s.width : s.width * fs;
    const float dx = std::cos(s.angle);
    const float dy = std::sin(s.angle);
    auto put = [&](int i, int j, float a) {
        f(static_cast<std::uint32_t>((j & mask) * size + (i & mask)), a);
    };
    auto emit = [&](int i, int j, float a) {
        if (a > 0.0f) {
            put(i, j, a);
        }
    };

    if (s.shape == Shape::Line) {
        const float len = s.length * fs;
        const float p0x = cx - 0.5f * len * dx;
        const float p0y = cy - 0.5f * len * dy;
        const float p1x = cx + 0.5f * len * dx;
        const float p1y = cy + 0.5f * len * dy;
        const float reach = 0.5f * w + 0.5f;
        const float inv_len = len > 0.0f ? 1.0f / len : 0.0f;
        auto shade = [&](int i, int j) {
            const float qx = static_cast<float>(i) + 0.5f - p0x;
            const float qy = static_cast<float>(j) + 0.5f - p0y;
            const float t = std::clamp(qx * dx + qy * dy, 0.0f, len);
            const float ex = qx - t * dx;
            const float ey = qy - t * dy;
            const float d = std::sqrt(ex * ex + ey * ey);
            const float m = 2.0f * t * inv_len - 1.0f;
            const float wu = w * (1.0f - s.taper * m * m);
            emit(i, j, s.ink * band_coverage(d, wu));
        };
        // Walk the major axis; on each column (row) only the band within `reach` of the line.
        // Away from the caps the distance to the segment is the perpendicular distance, linear
        // along the column, so only cap pixels need the square root.
        const bool x_major = std::abs(dx) >= std::abs(dy);
        const float ma = x_major ? dx : dy; // direction along the major axis
        const float mb = x_major ? dy : dx; // along the minor axis
        const float a0 = x_major ? p0x : p0y;
        const float b0 = x_major ? p0y : p0x;
        const float a1 = x_major ? p1x : p1y;
        const float abs_ma = std::abs(ma);
        const float band = reach / abs_ma;
        const float slope = mb / ma;
        const int i0 = floor_int(std::min(a0, a1) - reach + 0.5f);
        const int i1 = floor_int(std::max(a0, a1) + reach - 0.5f);
        // A fixed row count per column keeps the inner loop's trip count predictable; rows
        // past the reach get zero ink and are skipped by the caller's arithmetic.
        const int rows = floor_int(2.0f * band) + 1;
        const float taper_k = 4.0f * s.taper * inv_len * inv_len;
        for (int i = i0; i <= i1; ++i) {
            const float qa = static_cast<float>(i) + 0.5f - a0;
            const float bc = b0 + qa * slope; // centre line on this column
            const int j0 = floor_int(bc - band + 0.5f);
            const float tc = qa / ma; // along-distance at the centre line
            const float e0 = static_cast<float>(j0) + 0.5f - bc;
            const float t0 = tc + e0 * mb;
            const float t1 = t0 + static_cast<float>(rows - 1) * mb;
            if (std::min(t0, t1) >= 0.0f && std::max(t0, t1) <= len) {
                // Four rows at a time in SIMD lanes; the same operations in the same order as
                // one lane at a time, so the values do not depend on the grouping.
                for (int r0 = 0; r0 < rows; r0 += 4) {
                    const V4 r = V4{0.0f, 1.0f, 2.0f, 3.0f} + static_cast<float>(r0);
                    const V4 e = e0 + r;
                    const V4 m = (t0 + r * mb) - 0.5f * len;
                    const V4 wu = w * (1.0f - taper_k * m * m);
                    const V4 d = v4_abs(e) * abs_ma;
                    const V4 half = 0.5f * wu;
                    const V4 cov = v4_min(
                        v4_max(v4_min(d + 0.5f, half) - v4_max(d - 0.5f, -half), V4{} + 0.0f),
                        V4{} + 1.0f);
                    const V4 a = s.ink * cov;
                    const int n = std::min(4, rows - r0);
                    for (int q = 0; q < n; ++q) {
                        if (x_major) {
                            put(i, j0 + r0 + q, a[q]);
                        } else {
                            put(j0 + r0 + q, i, a[q]);
                        }
                    }
                }
            } else {
                for (int r = 0; r < rows; ++r) {
                    if (x_major) {
                        shade(i, j0 + r);
                    } else {
                        shade(j0 + r, i);
                    }
                }
            }
        }
        return;
    }

    if (s.shape == Shape::Dot) {
        const float reach = 0.5f * w + 0.5f;
        const int i0 = static_cast<int>(std::ceil(cx - reach - 0.5f));
        const int i1 = static_cast<int>(std::floor(cx + reach - 0.5f));
        const int j0 = static_cast<int>(std::ceil(cy - reach - 0.5f));
        const int j1 = static_cast<int>(std::floor(cy + reach - 0.5f));
        for (int j = j0; j <= j1; ++j) {
            for (int i = i0; i <= i1; ++i) {
                const float ex = static_cast<float>(i) + 0.5f - cx;
                const float ey = static_cast<float>(j) + 0.5f - cy;
                emit(i, j, s.ink * band_coverage(std::sqrt(ex * ex + ey * ey), w));
            }
        }
        return;
    }

    // Blob: soft ellipse, ink * (1 - r^2)^2 inside, a smooth edge with no hard outline.
    const float a =
        std::max(0.5f * (s.scaling == WidthScaling::Pixels ? s.length : s.length * fs), 0.5f * w);
    const float b = 0.5f * w;
    const float inv_a2 = 1.0f / (a * a);
    const float inv_b2 = 1.0f / (b * b);
    const int i0 = static_cast<int>(std::ceil(cx - a - 0.5f));
    const int i1 = static_cast<int>(std::floor(cx + a - 0.5f));
    const int j0 = static_cast<int>(std::ceil(cy - a - 0.5f));
    const int j1 = static_cast<int>(std::floor(cy + a - 0.5f));
    for (int j = j0; j <= j1; ++j) {
        for (int i = i0; i <= i1; ++i) {
            const float ex = static_cast<float>(i) + 0.5f - cx;
            const float ey = static_cast<float>(j) + 0.5f - cy;
            const float along = ex * dx + ey * dy;
            const float across = ey * dx - ex * dy;
            const float r2 = along * along * inv_a2 + across * across * inv_b2;
            if (r2 < 1.0f) {
                const float q = 1.0f - r2;
                emit(i, j, s.ink * q * q);
            }
        }
    }
}

} // namespace ink::tam
