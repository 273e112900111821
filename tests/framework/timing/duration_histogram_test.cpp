#include <ink/timing/duration_histogram.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace {

using ink::timing::DurationHistogram;

TEST(DurationHistogram, BucketsTileTheWholeRangeWithoutGaps) {
    EXPECT_EQ(DurationHistogram::BUCKET_COUNT, 7296u);
    EXPECT_EQ(DurationHistogram::bucket_low(0), 0);
    for (std::size_t i = 0; i + 1 < DurationHistogram::BUCKET_COUNT; ++i) {
        ASSERT_LE(DurationHistogram::bucket_low(i), DurationHistogram::bucket_high(i)) << i;
        ASSERT_EQ(DurationHistogram::bucket_high(i) + 1, DurationHistogram::bucket_low(i + 1)) << i;
    }
    EXPECT_EQ(DurationHistogram::bucket_high(DurationHistogram::BUCKET_COUNT - 1),
              std::numeric_limits<std::int64_t>::max());
}

TEST(DurationHistogram, SmallValuesAreExact) {
    for (std::int64_t v = 0; v < 256; ++v) {
        const std::size_t i = DurationHistogram::bucket_index(v);
        EXPECT_EQ(DurationHistogram::bucket_low(i), v);
        EXPECT_EQ(DurationHistogram::bucket_high(i), v);
    }
}

TEST(DurationHistogram, EveryValueLiesInItsBucketAndBucketsAreNarrow) {
    std::mt19937_64 rng(42);
    std::vector<std::int64_t> values = {
        256,        257,        511,           512,
        10'000'000, 16'670'000, 1'000'000'000, std::numeric_limits<std::int64_t>::max()};
    for (int i = 0; i < 100'000; ++i) {
        // Shifting by 1..63 spreads magnitudes over the whole range and keeps v < 2^63.
        const auto shift = static_cast<int>(1 + rng() % 63);
        values.push_back(static_cast<std::int64_t>(rng() >> shift));
    }
    for (const std::int64_t v : values) {
        const std::size_t i = DurationHistogram::bucket_index(v);
        ASSERT_LT(i, DurationHistogram::BUCKET_COUNT);
        const std::int64_t lo = DurationHistogram::bucket_low(i);
        const std::int64_t hi = DurationHistogram::bucket_high(i);
        ASSERT_LE(lo, v);
        ASSERT_GE(hi, v);
        if (v >= 256) {
            // width / low <= 1/128
            ASSERT_LE(static_cast<double>(hi - lo + 1) / static_cast<double>(lo),
                      DurationHistogram::RELATIVE_RESOLUTION)
                << v;
        }
    }
}

TEST(DurationHistogram, RanksGiveTheBucketUpperBoundOfTheExactOrderStatistic) {
    DurationHistogram h;
    std::vector<std::int64_t> values;
    std::mt19937_64 rng(7);
    for (int i = 0; i < 5'000; ++i) {
        const auto v = static_cast<std::int64_t>(1'000'000 + rng() % 50'000'000);
        values.push_back(v);
        h.add(v);
    }
    EXPECT_EQ(h.count(), 5'000u);
    std::sort(values.begin(), values.end());
    const std::array<std::uint64_t, 5> ranks = {1, 2'500, 4'750, 4'950, 5'000};
    std::array<std::int64_t, 5> out{};
    h.values_at_ranks(ranks, out);
    for (std::size_t k = 0; k < ranks.size(); ++k) {
        const std::int64_t exact = values[ranks[k] - 1];
        EXPECT_EQ(out[k], DurationHistogram::bucket_high(DurationHistogram::bucket_index(exact)));
        EXPECT_GE(out[k], exact);
        EXPECT_LE(static_cast<double>(out[k] - exact),
                  static_cast<double>(exact) * DurationHistogram::RELATIVE_RESOLUTION);
    }
}

TEST(DurationHistogram, ClearForgetsEverything) {
    DurationHistogram h;
    h.add(5);
    h.add(1'000);
    h.clear();
    EXPECT_EQ(h.count(), 0u);
    h.add(7);
    const std::array<std::uint64_t, 1> rank = {1};
    std::array<std::int64_t, 1> out{};
    h.values_at_ranks(rank, out);
    EXPECT_EQ(out[0], 7);
}

TEST(DurationHistogramDeath, RejectsMisuse) {
    DurationHistogram h;
    EXPECT_DEATH(h.add(-1), "negative");
    h.add(10);
    const std::array<std::uint64_t, 1> too_far = {2};
    std::array<std::int64_t, 1> out{};
    EXPECT_DEATH(h.values_at_ranks(too_far, out), "rank out of range");
}

} // namespace
