#include <ink/core/check.hpp>
#include <ink/timing/frame_stats.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace ink::timing {

FrameStats::FrameStats(std::size_t window, double budget_ms)
    : m_budget_ms(budget_ms), m_budget_ns(ms_to_ns(budget_ms)), m_window(window, m_budget_ns) {}

void FrameStats::add_frame_ns(std::int64_t duration_ns) {
    INK_CHECK(duration_ns >= 0, "FrameStats::add_frame_ns: negative frame time");
    std::int64_t sum = 0;
    INK_CHECK(!__builtin_add_overflow(m_run.sum_ns, duration_ns, &sum),
              "FrameStats::add_frame_ns: whole-run 64-bit nanosecond sum overflows (292 years)");
    m_run.sum_ns = sum;
    m_window.add(duration_ns);
    m_histogram.add(duration_ns);
    m_run.min_ns = m_run.count == 0 ? duration_ns : std::min(m_run.min_ns, duration_ns);
    m_run.max_ns = m_run.count == 0 ? duration_ns : std::max(m_run.max_ns, duration_ns);
    ++m_run.count;
    m_run.last_ns = duration_ns;
    if (duration_ns > m_budget_ns) {
        ++m_run.over_budget;
    }
    // Welford's update: numerically stable over billions of frames, where a running sum of
    // squares would lose everything to cancellation.
    const auto x = static_cast<double>(duration_ns);
    const double delta = x - m_run.welford_mean_ns;
    m_run.welford_mean_ns += delta / static_cast<double>(m_run.count);
    m_run.welford_m2 += delta * (x - m_run.welford_mean_ns);
}

void FrameStats::reset() {
    m_window.clear();
    m_histogram.clear();
    m_run = {};
}

FrameSummary FrameStats::window() const {
    return m_window.summary();
}

FrameSummary FrameStats::total() const {
    FrameSummary s;
    s.budget_ms = ns_to_ms(m_budget_ns);
    s.frames = static_cast<std::size_t>(m_run.count);
    s.exact_percentiles = false;
    if (m_run.count == 0) {
        return s;
    }
    const std::array<std::uint64_t, 3> ranks = {nearest_rank(m_run.count, 50.0),
                                                nearest_rank(m_run.count, 95.0),
                                                nearest_rank(m_run.count, 99.0)};
    std::array<std::int64_t, 3> values{};
    m_histogram.values_at_ranks(ranks, values);
    // A bucket's upper bound can lie past the largest frame seen; the exact order statistic
    // lies in [min, max], so clamping only moves the estimate towards it.
    for (auto& v : values) {
        v = std::clamp(v, m_run.min_ns, m_run.max_ns);
    }
    s.elapsed_ns = m_run.sum_ns;
    s.elapsed_ms = ns_to_ms(m_run.sum_ns);
    s.min_ms = ns_to_ms(m_run.min_ns);
    s.max_ms = ns_to_ms(m_run.max_ns);
    s.mean_ms = static_cast<double>(m_run.sum_ns) / static_cast<double>(m_run.count) / 1e6;
    s.median_ms = ns_to_ms(values[0]);
    s.p95_ms = ns_to_ms(values[1]);
    s.p99_ms = ns_to_ms(values[2]);
    s.stddev_ms =
        std::sqrt(std::max(0.0, m_run.welford_m2) / static_cast<double>(m_run.count)) / 1e6;
    s.fps = fps_of(m_run.count, m_run.sum_ns);
    s.over_budget = static_cast<std::size_t>(m_run.over_budget);
    // Exact when every value has its own bucket, or when there is one distinct value (the
    // clamp to [min, max] then returns it).
    s.exact_percentiles = m_run.min_ns == m_run.max_ns ||
                          m_run.max_ns < (std::int64_t{1} << DurationHistogram::SUB_BUCKET_BITS);
    return s;
}

} // namespace ink::timing
