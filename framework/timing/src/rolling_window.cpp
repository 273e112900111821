#include <ink/core/check.hpp>
#include <ink/timing/rolling_window.hpp>

#include <algorithm>
#include <cmath>

namespace ink::timing {

RollingWindow::RollingWindow(std::size_t capacity, std::int64_t budget_ns)
    : m_ring(capacity, 0), m_budget_ns(budget_ns) {
    INK_CHECK(capacity >= 1, "RollingWindow: capacity must be at least 1");
    INK_CHECK(budget_ns >= 0, "RollingWindow: negative budget");
    m_sorted.reserve(capacity);
}

void RollingWindow::add(std::int64_t duration_ns) {
    INK_CHECK(duration_ns >= 0, "RollingWindow::add: negative duration");
    if (m_size == m_ring.size()) {
        const std::int64_t old = m_ring[m_head];
        // Any element equal to `old` will do: equal values are indistinguishable.
        const auto it = std::lower_bound(m_sorted.begin(), m_sorted.end(), old);
        INK_ASSERT(it != m_sorted.end() && *it == old);
        m_sorted.erase(it);
        m_sum_ns -= old;
        if (old > m_budget_ns) {
            --m_over_budget;
        }
        --m_size;
    }
    std::int64_t sum = 0;
    INK_CHECK(!__builtin_add_overflow(m_sum_ns, duration_ns, &sum),
              "RollingWindow::add: 64-bit nanosecond sum overflows");
    m_sum_ns = sum;
    m_ring[m_head] = duration_ns;
    m_head = (m_head + 1) % m_ring.size();
    ++m_size;
    m_sorted.insert(std::upper_bound(m_sorted.begin(), m_sorted.end(), duration_ns), duration_ns);
    if (duration_ns > m_budget_ns) {
        ++m_over_budget;
    }
}

void RollingWindow::clear() {
    m_sorted.clear();
    m_head = 0;
    m_size = 0;
    m_sum_ns = 0;
    m_over_budget = 0;
}

std::span<const std::int64_t> RollingWindow::sorted_ns() const {
    return m_sorted;
}

std::int64_t RollingWindow::newest_ns() const {
    INK_CHECK(m_size > 0, "RollingWindow::newest_ns: empty window");
    return m_ring[(m_head + m_ring.size() - 1) % m_ring.size()];
}

std::vector<std::int64_t> RollingWindow::chronological_ns() const {
    std::vector<std::int64_t> out;
    out.reserve(m_size);
    const std::size_t first = (m_head + m_ring.size() - m_size) % m_ring.size();
    for (std::size_t i = 0; i < m_size; ++i) {
        out.push_back(m_ring[(first + i) % m_ring.size()]);
    }
    return out;
}

std::int64_t RollingWindow::percentile_ns(double p) const {
    INK_CHECK(m_size > 0, "RollingWindow::percentile_ns: empty window");
    return m_sorted[nearest_rank(m_size, p) - 1];
}

FrameSummary RollingWindow::summary() const {
    FrameSummary s;
    s.budget_ms = ns_to_ms(m_budget_ns);
    s.frames = m_size;
    if (m_size == 0) {
        return s;
    }
    const auto n = static_cast<double>(m_size);
    const double mean_ns = static_cast<double>(m_sum_ns) / n;
    // Two passes over at most `capacity` values: the mean first, then squared deviations from
    // it, which stays exact (0) for constant input where a sum of squares would not.
    double sq = 0.0;
    for (std::size_t i = 0; i < m_size; ++i) {
        const double d = static_cast<double>(m_sorted[i]) - mean_ns;
        sq += d * d;
    }
    s.elapsed_ns = m_sum_ns;
    s.elapsed_ms = ns_to_ms(m_sum_ns);
    s.min_ms = ns_to_ms(m_sorted.front());
    s.max_ms = ns_to_ms(m_sorted.back());
    s.mean_ms = mean_ns / 1e6;
    s.median_ms = ns_to_ms(percentile_ns(50.0));
    s.p95_ms = ns_to_ms(percentile_ns(95.0));
    s.p99_ms = ns_to_ms(percentile_ns(99.0));
    s.stddev_ms = std::sqrt(sq / n) / 1e6;
    s.fps = fps_of(m_size, m_sum_ns);
    s.over_budget = m_over_budget;
    s.exact_percentiles = true;
    return s;
}

} // namespace ink::timing
