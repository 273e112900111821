#include <ink/timing/frame_summary.hpp>
#include <ink/timing/rolling_window.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <deque>
#include <random>
#include <vector>

namespace {

using ink::timing::nearest_rank;
using ink::timing::RollingWindow;

constexpr std::int64_t MS = 1'000'000;

TEST(NearestRank, IsCeilOfPTimesNOverHundred) {
    EXPECT_EQ(nearest_rank(100, 99.0), 99u);
    EXPECT_EQ(nearest_rank(100, 95.0), 95u);
    EXPECT_EQ(nearest_rank(100, 50.0), 50u);
    EXPECT_EQ(nearest_rank(4, 50.0), 2u);      // lower middle for even n
    EXPECT_EQ(nearest_rank(5, 50.0), 3u);      // the middle for odd n
    EXPECT_EQ(nearest_rank(4, 95.0), 4u);      // ceil(3.8)
    EXPECT_EQ(nearest_rank(240, 99.0), 238u);  // ceil(237.6)
    EXPECT_EQ(nearest_rank(50, 99.0), 50u);    // below 100 values p99 is the maximum
    EXPECT_EQ(nearest_rank(1000, 99.0), 990u); // exactly 990: no floating-point rounding up
    EXPECT_EQ(nearest_rank(1000, 99.9), 999u);
    EXPECT_EQ(nearest_rank(7, 0.0), 1u);
    EXPECT_EQ(nearest_rank(7, 100.0), 7u);
    EXPECT_EQ(nearest_rank(1, 99.0), 1u);
}

TEST(NearestRankDeath, RejectsBadArguments) {
    EXPECT_DEATH((void)nearest_rank(0, 50.0), "no values");
    EXPECT_DEATH((void)nearest_rank(10, 100.5), "outside");
    EXPECT_DEATH((void)nearest_rank(10, -1.0), "outside");
}

TEST(RollingWindow, PercentilesAreObservedValuesByNearestRank) {
    RollingWindow w(100, 1'000 * MS);
    for (int i = 100; i >= 1; --i) { // added out of order on purpose
        w.add(i * MS);
    }
    EXPECT_EQ(w.percentile_ns(0.0), 1 * MS);
    EXPECT_EQ(w.percentile_ns(50.0), 50 * MS);
    EXPECT_EQ(w.percentile_ns(95.0), 95 * MS);
    EXPECT_EQ(w.percentile_ns(99.0), 99 * MS);
    EXPECT_EQ(w.percentile_ns(100.0), 100 * MS);
    const auto s = w.summary();
    EXPECT_EQ(s.median_ms, 50.0);
    EXPECT_EQ(s.p95_ms, 95.0);
    EXPECT_EQ(s.p99_ms, 99.0);
}

TEST(RollingWindow, DropsOldFramesExactly) {
    RollingWindow w(4, 16'670'000);
    for (const std::int64_t ms : {1, 2, 3, 4}) {
        w.add(ms * MS);
    }
    EXPECT_EQ(w.size(), 4u);
    EXPECT_EQ(w.sum_ns(), 10 * MS);
    w.add(100 * MS); // evicts the 1 ms frame, and only it
    EXPECT_EQ(w.size(), 4u);
    EXPECT_EQ(w.sum_ns(), 109 * MS);
    EXPECT_EQ(w.chronological_ns(), (std::vector<std::int64_t>{2 * MS, 3 * MS, 4 * MS, 100 * MS}));
    auto s = w.summary();
    EXPECT_EQ(s.frames, 4u);
    EXPECT_EQ(s.min_ms, 2.0);
    EXPECT_EQ(s.max_ms, 100.0);
    EXPECT_EQ(s.elapsed_ms, 109.0);
    EXPECT_EQ(s.over_budget, 1u);
    for (int i = 0; i < 4; ++i) { // four more frames push the 100 ms frame out
        w.add(5 * MS);
    }
    s = w.summary();
    EXPECT_EQ(s.max_ms, 5.0);
    EXPECT_EQ(s.min_ms, 5.0);
    EXPECT_EQ(s.over_budget, 0u);
    EXPECT_EQ(s.elapsed_ns, 20 * MS);
    EXPECT_EQ(s.fps, 200.0);
    EXPECT_EQ(s.stddev_ms, 0.0);
}

TEST(RollingWindow, EvictsOneOfSeveralEqualValues) {
    RollingWindow w(3, 0);
    for (const std::int64_t v : {5, 5, 5, 7}) {
        w.add(v);
    }
    EXPECT_EQ(std::vector<std::int64_t>(w.sorted_ns().begin(), w.sorted_ns().end()),
              (std::vector<std::int64_t>{5, 5, 7}));
    EXPECT_EQ(w.newest_ns(), 7);
}

TEST(RollingWindow, MatchesNaiveRecomputationOnRandomInput) {
    constexpr std::size_t CAP = 37;
    constexpr std::int64_t BUDGET = 16'670'000;
    RollingWindow w(CAP, BUDGET);
    std::deque<std::int64_t> naive;
    std::mt19937_64 rng(1234);
    for (int i = 0; i < 20'000; ++i) {
        // Few distinct values, so duplicates are common, plus occasional spikes and zeros.
        std::int64_t v = static_cast<std::int64_t>(rng() % 8) * 4 * MS;
        if (rng() % 50 == 0) {
            v = static_cast<std::int64_t>(rng() % 2'000) * MS;
        }
        w.add(v);
        naive.push_back(v);
        if (naive.size() > CAP) {
            naive.pop_front();
        }
        std::vector<std::int64_t> sorted(naive.begin(), naive.end());
        std::sort(sorted.begin(), sorted.end());
        const auto n = sorted.size();
        // ceil(p * n / 100) in integers, written independently of nearest_rank().
        const auto rank = [&](std::size_t p) { return sorted[(p * n + 99) / 100 - 1]; };
        std::int64_t sum = 0;
        std::size_t over = 0;
        for (const std::int64_t x : sorted) {
            sum += x;
            over += x > BUDGET ? 1 : 0;
        }
        const auto s = w.summary();
        ASSERT_EQ(s.frames, n);
        ASSERT_EQ(s.elapsed_ns, sum);
        ASSERT_EQ(s.min_ms, static_cast<double>(sorted.front()) / 1e6);
        ASSERT_EQ(s.max_ms, static_cast<double>(sorted.back()) / 1e6);
        ASSERT_EQ(s.median_ms, static_cast<double>(rank(50)) / 1e6);
        ASSERT_EQ(s.p95_ms, static_cast<double>(rank(95)) / 1e6);
        ASSERT_EQ(s.p99_ms, static_cast<double>(rank(99)) / 1e6);
        ASSERT_EQ(s.over_budget, over);
        ASSERT_EQ(w.chronological_ns(), std::vector<std::int64_t>(naive.begin(), naive.end()));
    }
}

TEST(RollingWindow, EmptyWindowReportsZeroFrames) {
    const RollingWindow w(8, 16'670'000);
    const auto s = w.summary();
    EXPECT_EQ(s.frames, 0u);
    EXPECT_EQ(s.elapsed_ns, 0);
    EXPECT_EQ(s.fps, 0.0);
    EXPECT_EQ(s.max_ms, 0.0);
    EXPECT_EQ(s.budget_ms, 16.67);
}

TEST(RollingWindowDeath, RejectsMisuse) {
    EXPECT_DEATH(RollingWindow(0, 0), "capacity");
    RollingWindow w(4, 0);
    EXPECT_DEATH(w.add(-1), "negative");
    EXPECT_DEATH((void)w.percentile_ns(50.0), "empty");
    EXPECT_DEATH((void)w.newest_ns(), "empty");
}

} // namespace
