#include <ink/timing/duration_histogram.hpp>
#include <ink/timing/frame_stats.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace {

using ink::timing::DurationHistogram;
using ink::timing::FrameStats;
using ink::timing::FrameSummary;

constexpr std::int64_t MS = 1'000'000;
constexpr std::int64_t DAY_NS = 86'400LL * 1'000'000'000LL;

// Adds `n` frames of duration_ns each.
void add_frames(FrameStats& stats, int n, std::int64_t duration_ns) {
    for (int i = 0; i < n; ++i) {
        stats.add_frame_ns(duration_ns);
    }
}

// The whole-run percentile is the upper bound of the exact value's histogram bucket.
void expect_within_resolution(double reported_ms, double exact_ms) {
    EXPECT_GE(reported_ms, exact_ms);
    EXPECT_LE(reported_ms, exact_ms * (1.0 + DurationHistogram::RELATIVE_RESOLUTION));
}

TEST(FrameStats, ConstantTenMsGivesHundredFpsAndP99TenMs) {
    FrameStats stats; // 240-frame window
    add_frames(stats, 1'000, 10 * MS);
    for (const FrameSummary& s : {stats.window(), stats.total()}) {
        EXPECT_EQ(s.fps, 100.0);
        EXPECT_EQ(s.p99_ms, 10.0);
        EXPECT_EQ(s.p95_ms, 10.0);
        EXPECT_EQ(s.median_ms, 10.0);
        EXPECT_EQ(s.min_ms, 10.0);
        EXPECT_EQ(s.max_ms, 10.0);
        EXPECT_EQ(s.mean_ms, 10.0);
        EXPECT_EQ(s.stddev_ms, 0.0);
        EXPECT_EQ(s.over_budget, 0u);
        EXPECT_TRUE(s.exact_percentiles);
    }
    EXPECT_EQ(stats.window().frames, 240u);
    EXPECT_EQ(stats.window().elapsed_ms, 2'400.0);
    EXPECT_EQ(stats.total().frames, 1'000u);
    EXPECT_EQ(stats.total().elapsed_ms, 10'000.0);
}

TEST(FrameStats, OneLongFrameInAHundredHalvesFpsInsteadOfAveragingRates) {
    FrameStats stats(100);
    add_frames(stats, 99, 10 * MS);
    stats.add_frame_ns(1'000 * MS);
    // The wrong way, for contrast: the mean of per-frame rates 1/dt.
    const double mean_of_rates = (99 * 100.0 + 1 * 1.0) / 100.0;
    EXPECT_NEAR(mean_of_rates, 99.0, 0.02);

    const FrameSummary w = stats.window();
    EXPECT_EQ(w.frames, 100u);
    EXPECT_EQ(w.elapsed_ns, 1'990 * MS);
    EXPECT_NEAR(w.fps, 100.0 / 1.99, 1e-9);
    EXPECT_NEAR(w.fps, 50.25, 0.01);
    EXPECT_GT(std::abs(w.fps - mean_of_rates), 40.0);
    EXPECT_EQ(w.max_ms, 1'000.0);
    EXPECT_EQ(w.min_ms, 10.0);
    EXPECT_NEAR(w.mean_ms, 19.9, 1e-12);
    // Nearest rank: p99 of 100 frames is the 99th smallest, a 10 ms frame; the one long frame
    // is the 100th (p100 = max).
    EXPECT_EQ(w.p99_ms, 10.0);
    EXPECT_EQ(w.p95_ms, 10.0);
    EXPECT_EQ(w.median_ms, 10.0);
    // Population: sqrt((99 * 9.9^2 + 980.1^2) / 100) = sqrt(9702.99).
    EXPECT_NEAR(w.stddev_ms, std::sqrt(9'702.99), 1e-9);
    EXPECT_EQ(w.over_budget, 1u);

    const FrameSummary t = stats.total();
    EXPECT_EQ(t.elapsed_ns, w.elapsed_ns);
    EXPECT_EQ(t.fps, w.fps);
    EXPECT_EQ(t.max_ms, 1'000.0);
    EXPECT_EQ(t.min_ms, 10.0);
    EXPECT_EQ(t.mean_ms, w.mean_ms);
    EXPECT_NEAR(t.stddev_ms, w.stddev_ms, 1e-9);
    EXPECT_EQ(t.over_budget, 1u);
    EXPECT_FALSE(t.exact_percentiles);
    expect_within_resolution(t.p99_ms, 10.0);
    expect_within_resolution(t.median_ms, 10.0);
}

TEST(FrameStats, P99IsTheLongFrameOnceItIsOverOnePercent) {
    FrameStats stats(50);
    add_frames(stats, 49, 10 * MS);
    stats.add_frame_ns(1'000 * MS);
    EXPECT_EQ(stats.window().p99_ms, 1'000.0); // rank ceil(0.99 * 50) = 50
    EXPECT_EQ(stats.window().p95_ms, 10.0);    // rank ceil(0.95 * 50) = 48
    EXPECT_EQ(stats.total().p99_ms, 1'000.0);  // clamped to the exact max
}

TEST(FrameStats, WindowAndTotalsAreSeparate) {
    FrameStats stats(10);
    add_frames(stats, 10, 10 * MS);
    add_frames(stats, 10, 20 * MS);
    const FrameSummary w = stats.window();
    EXPECT_EQ(w.frames, 10u);
    EXPECT_EQ(w.min_ms, 20.0);
    EXPECT_EQ(w.fps, 50.0);
    const FrameSummary t = stats.total();
    EXPECT_EQ(t.frames, 20u);
    EXPECT_EQ(t.elapsed_ms, 300.0);
    EXPECT_EQ(t.min_ms, 10.0);
    EXPECT_EQ(t.max_ms, 20.0);
    EXPECT_EQ(t.mean_ms, 15.0);
    EXPECT_NEAR(t.stddev_ms, 5.0, 1e-12);
    EXPECT_NEAR(t.fps, 20.0 / 0.3, 1e-9);
    EXPECT_EQ(stats.frame_count(), 20u);
}

TEST(FrameStats, BeforeAndAtTheFirstFrame) {
    FrameStats stats;
    for (const FrameSummary& s : {stats.window(), stats.total()}) {
        EXPECT_EQ(s.frames, 0u);
        EXPECT_EQ(s.elapsed_ns, 0);
        EXPECT_EQ(s.fps, 0.0);
        EXPECT_EQ(s.p99_ms, 0.0);
    }
    EXPECT_EQ(stats.last_ns(), 0);
    stats.add_frame_ns(16 * MS);
    for (const FrameSummary& s : {stats.window(), stats.total()}) {
        EXPECT_EQ(s.frames, 1u);
        EXPECT_EQ(s.min_ms, 16.0);
        EXPECT_EQ(s.max_ms, 16.0);
        EXPECT_EQ(s.mean_ms, 16.0);
        EXPECT_EQ(s.median_ms, 16.0);
        EXPECT_EQ(s.p99_ms, 16.0);
        EXPECT_EQ(s.stddev_ms, 0.0);
        EXPECT_EQ(s.fps, 62.5);
    }
    EXPECT_EQ(stats.last_ns(), 16 * MS);
}

TEST(FrameStats, ZeroLengthFramesCountButDoNotDivideByZero) {
    FrameStats stats;
    add_frames(stats, 3, 0);
    for (const FrameSummary& s : {stats.window(), stats.total()}) {
        EXPECT_EQ(s.frames, 3u);
        EXPECT_EQ(s.elapsed_ns, 0);
        EXPECT_EQ(s.fps, 0.0); // undefined; exported as null
        EXPECT_EQ(s.max_ms, 0.0);
        EXPECT_EQ(s.stddev_ms, 0.0);
        EXPECT_FALSE(std::isnan(s.mean_ms));
    }
    stats.add_frame_ns(10 * MS);
    for (const FrameSummary& s : {stats.window(), stats.total()}) {
        EXPECT_EQ(s.frames, 4u);
        EXPECT_EQ(s.fps, 400.0); // 4 frames in 10 ms
        EXPECT_EQ(s.min_ms, 0.0);
        EXPECT_EQ(s.median_ms, 0.0); // rank 2 of {0, 0, 0, 10}
        EXPECT_EQ(s.p99_ms, 10.0);
        EXPECT_EQ(s.mean_ms, 2.5);
    }
}

TEST(FrameStats, BudgetIsStrictlyGreaterThan) {
    FrameStats stats(2); // budget 16.67 ms = 16'670'000 ns
    EXPECT_EQ(stats.budget_ns(), 16'670'000);
    stats.add_frame_ns(16'670'000);
    EXPECT_EQ(stats.window().over_budget, 0u);
    stats.add_frame_ns(16'670'001);
    EXPECT_EQ(stats.window().over_budget, 1u);
    stats.add_frame_ns(1);
    stats.add_frame_ns(1); // the over-budget frame leaves the window, not the totals
    EXPECT_EQ(stats.window().over_budget, 0u);
    EXPECT_EQ(stats.total().over_budget, 1u);

    FrameStats thirty(8, 33.3);
    thirty.add_frame_ns(20 * MS);
    thirty.add_frame_ns(40 * MS);
    EXPECT_EQ(thirty.total().over_budget, 1u);
    EXPECT_EQ(thirty.total().budget_ms, 33.3);
}

TEST(FrameStats, LongPauseIsReportedNotHidden) {
    FrameStats stats;
    add_frames(stats, 60, 16'666'667);
    stats.add_frame_ns(5'000 * MS); // minimised window or breakpoint
    const FrameSummary w = stats.window();
    EXPECT_EQ(w.max_ms, 5'000.0);
    EXPECT_EQ(w.over_budget, 1u);
    EXPECT_EQ(w.elapsed_ns, 60 * 16'666'667LL + 5'000 * MS);
    EXPECT_NEAR(w.fps, 61.0 / 6.00000002, 1e-9);
}

TEST(FrameStats, DayLongRunKeepsExactSums) {
    // One day at 60 Hz as the clock really delivers it: 16.666666 / .667 / .667 ms.
    FrameStats stats;
    std::int64_t frames = 0;
    for (int i = 0; i < 1'728'000; ++i) {
        stats.add_frame_ns(16'666'666);
        stats.add_frame_ns(16'666'667);
        stats.add_frame_ns(16'666'667);
        frames += 3;
    }
    const FrameSummary t = stats.total();
    EXPECT_EQ(static_cast<std::int64_t>(t.frames), frames);
    EXPECT_EQ(t.elapsed_ns, DAY_NS); // 86'400'000'000'000 exactly
    EXPECT_EQ(t.fps, 60.0);
    EXPECT_EQ(t.min_ms, 16.666666);
    EXPECT_EQ(t.max_ms, 16.666667);
    EXPECT_NEAR(t.mean_ms, 50.0 / 3.0, 1e-12);
    EXPECT_NEAR(t.stddev_ms, std::sqrt(2.0 / 9.0) / 1e6, 1e-12); // sqrt(2/9) ns
    EXPECT_EQ(t.p99_ms, 16.666667); // bucket bound clamped to the exact max
    EXPECT_EQ(stats.window().frames, 240u);
    EXPECT_EQ(stats.window().fps, 60.0);
}

TEST(FrameStats, MultiDayFramesStayExact) {
    FrameStats stats(4);
    add_frames(stats, 3, DAY_NS);
    stats.add_frame_ns(1);
    const FrameSummary t = stats.total();
    EXPECT_EQ(t.elapsed_ns, 3 * DAY_NS + 1);
    EXPECT_EQ(t.max_ms, 86'400'000.0);
    EXPECT_EQ(t.min_ms, 1e-6);
    EXPECT_EQ(stats.window().elapsed_ns, 3 * DAY_NS + 1);
    EXPECT_EQ(stats.window().p99_ms, 86'400'000.0);
    EXPECT_NEAR(t.fps, 4.0 / (3 * 86'400.0), 1e-15);
}

TEST(FrameStats, TotalPercentilesStayWithinHistogramResolution) {
    constexpr int N = 10'000;
    FrameStats stats(N); // the window holds every frame, so it gives the exact answer
    std::mt19937_64 rng(99);
    for (int i = 0; i < N; ++i) {
        stats.add_frame_ns(5 * MS + static_cast<std::int64_t>(rng() % (45 * MS)));
    }
    const FrameSummary w = stats.window();
    const FrameSummary t = stats.total();
    EXPECT_EQ(t.elapsed_ns, w.elapsed_ns);
    EXPECT_EQ(t.min_ms, w.min_ms);
    EXPECT_EQ(t.max_ms, w.max_ms);
    EXPECT_EQ(t.fps, w.fps);
    EXPECT_EQ(t.over_budget, w.over_budget);
    EXPECT_NEAR(t.mean_ms, w.mean_ms, 1e-9);
    EXPECT_NEAR(t.stddev_ms, w.stddev_ms, 1e-9);
    expect_within_resolution(t.median_ms, w.median_ms);
    expect_within_resolution(t.p95_ms, w.p95_ms);
    expect_within_resolution(t.p99_ms, w.p99_ms);
}

TEST(FrameStats, ResetForgetsEverything) {
    FrameStats stats(4);
    stats.add_frame_ns(50 * MS);
    stats.reset();
    EXPECT_EQ(stats.frame_count(), 0u);
    EXPECT_EQ(stats.window().frames, 0u);
    EXPECT_EQ(stats.total().frames, 0u);
    stats.add_frame_ns(10 * MS);
    EXPECT_EQ(stats.total().max_ms, 10.0);
    EXPECT_EQ(stats.total().over_budget, 0u);
}

TEST(FrameStatsDeath, RejectsNegativeFramesAndOverflow) {
    FrameStats stats;
    EXPECT_DEATH(stats.add_frame_ns(-1), "negative");
    stats.add_frame_ns(std::numeric_limits<std::int64_t>::max() - 10);
    EXPECT_DEATH(stats.add_frame_ns(11), "overflow");
}

} // namespace
