#include "canvas.hpp"

#include <ink/core/check.hpp>

#include <algorithm>
#include <bit>

namespace ink::tam::detail {

Canvas::Canvas(int size, bool pyramid, int resolutions) : m_size(size), m_resolutions(resolutions) {
    INK_CHECK(size >= 8 && std::has_single_bit(static_cast<unsigned>(size)),
              "canvas size must be a power of two >= 8");
    // Coarsest pyramid level is a 4x4 grid: a 2x2 or 1x1 level says nothing about placement.
    m_levels = std::max(1, std::countr_zero(static_cast<unsigned>(size)) - 1);
    INK_CHECK(resolutions >= 1 && resolutions <= m_levels, "too many deficit resolutions");
    for (int p = 0; p < m_levels; ++p) {
        const auto n = static_cast<std::size_t>(size >> p) * static_cast<std::size_t>(size >> p);
        m_paper.emplace_back(n, 1.0f);
        m_h.emplace_back(n, 0.0f);
        m_dirty.emplace_back();
        m_mark.emplace_back(n, 0);
    }
    for (int k = 0; k < resolutions; ++k) {
        const auto n = static_cast<std::size_t>(size >> k) * static_cast<std::size_t>(size >> k);
        m_deficit.emplace_back(n, 0.0f);
        // With the pyramid, D_k averages the levels coarser than k (at k itself darkness only
        // lands on paper, which the stroke's own coverage already measures); without it, D_k is
        // the deficit at k alone.
        const bool coarser = pyramid && k + 1 < m_levels;
        m_first.push_back(coarser ? k + 1 : k);
        m_last.push_back(coarser ? m_levels - 1 : k);
        m_weight.push_back(1.0f / static_cast<float>(m_last.back() - m_first.back() + 1));
    }
    rebuild_deficits();
}

float Canvas::deficit_of(int p, std::uint32_t cell) const {
    // Signed: a cell already darker than the target counts against a stroke that darkens it.
    const double ink = 1.0 - static_cast<double>(m_paper[p][cell]);
    return static_cast<float>((m_target - ink) / m_target);
}

void Canvas::set_target(double target) {
    INK_CHECK(target > 0.0 && target <= 1.0, "target tone must be in (0, 1]");
    m_target = target;
    rebuild_deficits();
}

void Canvas::clear() {
    for (auto& level : m_paper) {
        std::fill(level.begin(), level.end(), 1.0f);
    }
    m_ink_sum = 0.0;
    rebuild_deficits();
}

void Canvas::rebuild_deficits() {
    for (int p = 0; p < m_levels; ++p) {
        for (std::uint32_t c = 0; c < m_h[p].size(); ++c) {
            m_h[p][c] = deficit_of(p, c);
        }
    }
    for (int k = 0; k < m_resolutions; ++k) {
        const int side = m_size >> k;
        for (int y = 0; y < side; ++y) {
            for (int x = 0; x < side; ++x) {
                float sum = 0.0f;
                for (int p = m_first[k]; p <= m_last[k]; ++p) {
                    const int s = p - k;
                    sum += m_h[p][static_cast<std::uint32_t>((y >> s) * (side >> s) + (x >> s))];
                }
                m_deficit[k][static_cast<std::uint32_t>(y * side + x)] = sum * m_weight[k];
            }
        }
    }
}

void Canvas::add(const Stroke& stroke) {
    m_scratch.clear();
    for_each_pixel(stroke, m_size, [&](std::uint32_t index, float ink) {
        m_scratch.push_back({index, ink});
    });
    add(m_scratch);
}

void Canvas::add(const std::vector<Covered>& pixels) {
    auto& base = m_paper[0];
    m_dirty[0].clear();
    for (const Covered& c : pixels) {
        const float before = base[c.index];
        const float after = before * (1.0f - c.ink);
        base[c.index] = after;
        m_ink_sum += static_cast<double>(before) - static_cast<double>(after);
        if (m_mark[0][c.index] == 0) {
            m_mark[0][c.index] = 1;
            m_dirty[0].push_back(c.index);
        }
    }
    // Box pyramid: every parent of a changed cell is recomputed from its four children.
    for (int p = 1; p < m_levels; ++p) {
        const std::uint32_t child_side = static_cast<std::uint32_t>(m_size >> (p - 1));
        const std::uint32_t side = child_side >> 1;
        m_dirty[p].clear();
        for (std::uint32_t c : m_dirty[p - 1]) {
            const std::uint32_t parent = (c / child_side >> 1) * side + (c % child_side >> 1);
            if (m_mark[p][parent] == 0) {
                m_mark[p][parent] = 1;
                m_dirty[p].push_back(parent);
            }
        }
        const auto& child = m_paper[p - 1];
        for (std::uint32_t c : m_dirty[p]) {
            const std::uint32_t x = (c % side) * 2;
            const std::uint32_t y = (c / side) * 2;
            const std::uint32_t i = y * child_side + x;
            m_paper[p][c] = 0.25f * ((child[i] + child[i + 1]) +
                                     (child[i + child_side] + child[i + child_side + 1]));
        }
    }
    // Deficit deltas: a changed cell at level p shifts D_k over its descendants at k <= p.
    for (int p = 0; p < m_levels; ++p) {
        const std::uint32_t side = static_cast<std::uint32_t>(m_size >> p);
        for (std::uint32_t c : m_dirty[p]) {
            m_mark[p][c] = 0;
            const float h = deficit_of(p, c);
            const float delta = h - m_h[p][c];
            m_h[p][c] = h;
            if (delta == 0.0f) {
                continue;
            }
            for (int k = 0; k < m_resolutions; ++k) {
                if (p < m_first[k] || p > m_last[k]) {
                    continue;
                }
                const int s = p - k;
                const std::uint32_t kside = side << s;
                const std::uint32_t x0 = (c % side) << s;
                const std::uint32_t y0 = (c / side) << s;
                const std::uint32_t block = 1u << s;
                const float d = delta * m_weight[k];
                float* row = m_deficit[k].data() + y0 * kside + x0;
                for (std::uint32_t y = 0; y < block; ++y, row += kside) {
                    for (std::uint32_t x = 0; x < block; ++x) {
                        row[x] += d;
                    }
                }
            }
        }
    }
}

} // namespace ink::tam::detail
