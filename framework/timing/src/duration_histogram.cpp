#include <ink/core/check.hpp>
#include <ink/timing/duration_histogram.hpp>

#include <algorithm>
#include <bit>

namespace ink::timing {

namespace {

constexpr std::uint64_t EXACT = std::uint64_t{1} << DurationHistogram::SUB_BUCKET_BITS;
constexpr std::uint64_t HALF = EXACT / 2;

} // namespace

DurationHistogram::DurationHistogram() : m_counts(BUCKET_COUNT, 0) {}

void DurationHistogram::add(std::int64_t duration_ns) {
    INK_CHECK(duration_ns >= 0, "DurationHistogram::add: negative duration");
    ++m_counts[bucket_index(duration_ns)];
    ++m_count;
}

void DurationHistogram::clear() {
    std::fill(m_counts.begin(), m_counts.end(), 0);
    m_count = 0;
}

std::size_t DurationHistogram::bucket_index(std::int64_t duration_ns) {
    INK_CHECK(duration_ns >= 0, "DurationHistogram::bucket_index: negative duration");
    const auto v = static_cast<std::uint64_t>(duration_ns);
    if (v < EXACT) {
        return static_cast<std::size_t>(v);
    }
    // Keep the top SUB_BUCKET_BITS bits: `top` is in [HALF, EXACT) and the bucket is
    // [top << shift, (top + 1) << shift).
    const int msb = std::bit_width(v) - 1;
    const int shift = msb - (SUB_BUCKET_BITS - 1);
    const std::uint64_t top = v >> shift;
    return static_cast<std::size_t>(EXACT + static_cast<std::uint64_t>(shift - 1) * HALF +
                                    (top - HALF));
}

std::int64_t DurationHistogram::bucket_low(std::size_t index) {
    INK_CHECK(index < BUCKET_COUNT, "DurationHistogram::bucket_low: no such bucket");
    if (index < EXACT) {
        return static_cast<std::int64_t>(index);
    }
    const std::uint64_t k = index - EXACT;
    const std::uint64_t shift = k / HALF + 1;
    const std::uint64_t top = k % HALF + HALF;
    return static_cast<std::int64_t>(top << shift);
}

std::int64_t DurationHistogram::bucket_high(std::size_t index) {
    INK_CHECK(index < BUCKET_COUNT, "DurationHistogram::bucket_high: no such bucket");
    if (index < EXACT) {
        return static_cast<std::int64_t>(index);
    }
    const std::uint64_t shift = (index - EXACT) / HALF + 1;
    // low + width - 1; the last bucket ends exactly at INT64_MAX.
    return static_cast<std::int64_t>(static_cast<std::uint64_t>(bucket_low(index)) +
                                     ((std::uint64_t{1} << shift) - 1));
}

void DurationHistogram::values_at_ranks(std::span<const std::uint64_t> ranks,
                                        std::span<std::int64_t> out) const {
    INK_CHECK(ranks.size() == out.size(), "values_at_ranks: ranks and out differ in size");
    std::uint64_t seen = 0;
    std::size_t bucket = 0;
    for (std::size_t i = 0; i < ranks.size(); ++i) {
        INK_CHECK(ranks[i] >= 1 && ranks[i] <= m_count, "values_at_ranks: rank out of range");
        INK_CHECK(i == 0 || ranks[i] >= ranks[i - 1], "values_at_ranks: ranks not ascending");
        while (seen + m_counts[bucket] < ranks[i]) {
            seen += m_counts[bucket];
            ++bucket;
        }
        out[i] = bucket_high(bucket);
    }
}

} // namespace ink::timing
