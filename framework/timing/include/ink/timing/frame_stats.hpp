#pragma once
// FrameStats: a rolling window of the last N frame times plus whole-run totals in bounded
// memory. Used for CPU frames (FrameTimer) and for every GPU pass (GpuPassTimes).

#include <ink/timing/duration_histogram.hpp>
#include <ink/timing/frame_summary.hpp>
#include <ink/timing/rolling_window.hpp>

#include <cstddef>
#include <cstdint>

namespace ink::timing {

/// Frame-time statistics: window() over the last `window` frames (exact), total() over every
/// frame since construction or reset() (exact sums, min, max, mean, budget count; Welford
/// standard deviation; percentiles from a DurationHistogram, at most 0.78% high).
class FrameStats {
  public:
    /// A window of `window` (>= 1) frames; frames longer than budget_ms count as over budget.
    explicit FrameStats(std::size_t window = DEFAULT_WINDOW, double budget_ms = DEFAULT_BUDGET_MS);

    /// Adds one frame of duration_ns (>= 0; zero-length frames are counted as frames).
    void add_frame_ns(std::int64_t duration_ns);
    /// Forgets every frame, window and totals.
    void reset();

    /// Figures over the last window_capacity() frames (fewer before that many were added).
    [[nodiscard]] FrameSummary window() const;
    /// Figures over every frame since construction or reset().
    [[nodiscard]] FrameSummary total() const;

    /// Frames added since construction or reset().
    [[nodiscard]] std::uint64_t frame_count() const { return m_run.count; }
    /// The most recent frame's duration; 0 before the first frame.
    [[nodiscard]] std::int64_t last_ns() const { return m_run.last_ns; }
    /// The rolling window's length in frames.
    [[nodiscard]] std::size_t window_capacity() const { return m_window.capacity(); }
    /// The budget in milliseconds, as given.
    [[nodiscard]] double budget_ms() const { return m_budget_ms; }
    /// The budget in nanoseconds that frames are compared against (> budget is over).
    [[nodiscard]] std::int64_t budget_ns() const { return m_budget_ns; }
    /// The rolling window itself (exact order statistics).
    [[nodiscard]] const RollingWindow& rolling() const { return m_window; }
    /// The whole-run histogram.
    [[nodiscard]] const DurationHistogram& histogram() const { return m_histogram; }

  private:
    // Whole-run totals: what reset() clears besides the window and the histogram.
    struct Run {
        std::uint64_t count = 0;
        std::int64_t sum_ns = 0;
        std::int64_t min_ns = 0;
        std::int64_t max_ns = 0;
        std::int64_t last_ns = 0;
        std::uint64_t over_budget = 0;
        double welford_mean_ns = 0.0; // running mean and sum of squared deviations
        double welford_m2 = 0.0;
    };
    double m_budget_ms;
    std::int64_t m_budget_ns;
    RollingWindow m_window;
    DurationHistogram m_histogram;
    Run m_run;
};

} // namespace ink::timing
