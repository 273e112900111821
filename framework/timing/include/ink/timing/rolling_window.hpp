#pragma once
// RollingWindow: the last N durations, with exact order statistics. CPU frame times and every
// GPU pass use this one implementation (through FrameStats).

#include <ink/timing/frame_summary.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace ink::timing {

/// The most recent `capacity` durations in nanoseconds. Adding evicts the oldest once full.
/// Keeps a sorted copy beside the ring (O(capacity) memmove per add, no allocation after
/// construction), so percentiles are exact and summary() is a const, allocation-free query.
class RollingWindow {
  public:
    /// capacity >= 1 durations; over_budget counts durations > budget_ns.
    RollingWindow(std::size_t capacity, std::int64_t budget_ns);

    /// Adds one duration (>= 0 ns), evicting the oldest when full.
    void add(std::int64_t duration_ns);
    /// Forgets every duration.
    void clear();

    /// How many durations the window holds now (<= capacity()).
    [[nodiscard]] std::size_t size() const { return m_size; }
    /// The most durations it holds.
    [[nodiscard]] std::size_t capacity() const { return m_ring.size(); }
    /// Exact sum of the held durations.
    [[nodiscard]] std::int64_t sum_ns() const { return m_sum_ns; }
    /// The held durations in ascending order.
    [[nodiscard]] std::span<const std::int64_t> sorted_ns() const;
    /// The newest duration; the window must not be empty.
    [[nodiscard]] std::int64_t newest_ns() const;
    /// The held durations, oldest first (copies; for tests and export).
    [[nodiscard]] std::vector<std::int64_t> chronological_ns() const;
    /// Nearest-rank percentile (see nearest_rank()); the window must not be empty.
    [[nodiscard]] std::int64_t percentile_ns(double p) const;
    /// All figures over the held durations.
    [[nodiscard]] FrameSummary summary() const;

  private:
    std::vector<std::int64_t> m_ring;   // capacity slots, m_head is the next write
    std::vector<std::int64_t> m_sorted; // the same m_size values, ascending
    std::size_t m_head = 0;
    std::size_t m_size = 0;
    std::int64_t m_sum_ns = 0;
    std::size_t m_over_budget = 0;
    std::int64_t m_budget_ns;
};

} // namespace ink::timing
