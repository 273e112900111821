#pragma once
// DurationHistogram: fixed-size log-linear histogram of nanosecond durations (HDR-histogram
// layout) for whole-run percentiles of runs of any length in bounded memory.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace ink::timing {

/// Counts durations in [0, 2^63) ns in BUCKET_COUNT buckets: values below 2^SUB_BUCKET_BITS ns
/// get one bucket each (exact); above that every power of two is split into 2^(SUB_BUCKET_BITS-1)
/// equal buckets, so a bucket is at most 1/128 (0.78%) as wide as its lower bound.
/// 57 KiB of 64-bit counters, allocated once; add() is O(1).
class DurationHistogram {
  public:
    /// log2 of the number of exact buckets at the bottom of the range.
    static constexpr int SUB_BUCKET_BITS = 8;
    /// Buckets for the whole non-negative int64 range.
    static constexpr std::size_t BUCKET_COUNT =
        (std::size_t{1} << SUB_BUCKET_BITS) +
        (63 - SUB_BUCKET_BITS) * (std::size_t{1} << (SUB_BUCKET_BITS - 1));
    /// The largest relative bucket width (width / lower bound) above the exact range.
    static constexpr double RELATIVE_RESOLUTION = 1.0 / (1 << (SUB_BUCKET_BITS - 1));

    /// An empty histogram.
    DurationHistogram();

    /// Counts one duration (>= 0 ns).
    void add(std::int64_t duration_ns);
    /// Forgets every count.
    void clear();
    /// How many durations were counted.
    [[nodiscard]] std::uint64_t count() const { return m_count; }

    /// For each 1-based rank in `ranks` (ascending, each in [1, count()]), writes the highest
    /// value of the bucket holding the rank-th smallest duration: never below the exact order
    /// statistic, and above it by less than one bucket width. One pass over the buckets.
    void values_at_ranks(std::span<const std::uint64_t> ranks, std::span<std::int64_t> out) const;

    /// The bucket that counts duration_ns.
    [[nodiscard]] static std::size_t bucket_index(std::int64_t duration_ns);
    /// The smallest duration bucket `index` counts.
    [[nodiscard]] static std::int64_t bucket_low(std::size_t index);
    /// The largest duration bucket `index` counts.
    [[nodiscard]] static std::int64_t bucket_high(std::size_t index);

  private:
    std::vector<std::uint64_t> m_counts;
    std::uint64_t m_count = 0;
};

} // namespace ink::timing
