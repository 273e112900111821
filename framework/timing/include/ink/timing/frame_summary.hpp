#pragma once
// FrameSummary: the figures reported for a set of frame (or GPU pass) durations, and the
// percentile definition every figure uses. See docs/timing.md.

#include <cstddef>
#include <cstdint>

namespace ink::timing {

/// Default frame budget: one 60 Hz refresh, in milliseconds.
inline constexpr double DEFAULT_BUDGET_MS = 16.67;
/// Default rolling-window length in frames (4 s at 60 Hz).
inline constexpr std::size_t DEFAULT_WINDOW = 240;

/// Statistics over a set of durations. With frames == 0 every figure is 0.
struct FrameSummary {
    std::size_t frames = 0;        ///< how many durations the figures cover
    double elapsed_ms = 0.0;       ///< sum of the durations (exact: from a 64-bit ns sum)
    double min_ms = 0.0;           ///< shortest duration
    double mean_ms = 0.0;          ///< elapsed_ms / frames
    double median_ms = 0.0;        ///< nearest-rank 50th percentile (an observed value)
    double p95_ms = 0.0;           ///< nearest-rank 95th percentile
    double p99_ms = 0.0;           ///< nearest-rank 99th percentile
    double max_ms = 0.0;           ///< longest duration
    double stddev_ms = 0.0;        ///< population standard deviation (divides by frames)
    double fps = 0.0;              ///< frames / elapsed seconds; 0 when elapsed is 0 (undefined)
    std::size_t over_budget = 0;   ///< durations strictly longer than the budget
    std::int64_t elapsed_ns = 0;   ///< the exact sum behind elapsed_ms and fps
    double budget_ms = 0.0;        ///< the budget over_budget compares against
    bool exact_percentiles = true; ///< false when percentiles come from the run histogram
};

/// Nearest-rank percentile: the 1-based rank of the p-th percentile of n sorted values,
/// ceil(p / 100 * n) clamped to [1, n], computed in integers (p resolved to 1e-4). p in [0, 100],
/// n > 0. The result is always an observed value: p0 is the minimum, p100 the maximum.
[[nodiscard]] std::uint64_t nearest_rank(std::uint64_t n, double p);

/// Nanoseconds to milliseconds as a double (one correctly rounded division).
[[nodiscard]] constexpr double ns_to_ms(std::int64_t ns) {
    return static_cast<double>(ns) / 1e6;
}

/// Milliseconds to the nearest nanosecond (for budgets given in ms).
[[nodiscard]] std::int64_t ms_to_ns(double ms);

/// frames / (elapsed_ns * 1e-9), or 0 when elapsed_ns is 0.
[[nodiscard]] double fps_of(std::uint64_t frames, std::int64_t elapsed_ns);

} // namespace ink::timing
