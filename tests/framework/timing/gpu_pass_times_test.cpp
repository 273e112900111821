#include <ink/timing/frame_stats.hpp>
#include <ink/timing/gpu_pass_times.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace {

using ink::timing::FrameStats;
using ink::timing::GpuPassTimes;
using ink::timing::GpuTimingState;

const std::vector<std::string> PASSES = {"scene", "outline", "edges", "hud"};

TEST(GpuPassTimes, ConvertsTicksWithThePeriod) {
    GpuPassTimes gpu(PASSES, 52.08, 64, true); // e.g. a 19.2 MHz timestamp counter
    const std::array<std::uint64_t, 8> ticks = {1'000, 2'000, 2'000, 2'100,
                                                2'100, 2'101, 5'000, 5'000};
    gpu.record(0, ticks);
    EXPECT_EQ(gpu.state(), GpuTimingState::Available);
    EXPECT_EQ(gpu.last_ms("scene"), 52'080.0 / 1e6);
    EXPECT_EQ(gpu.last_ms("outline"), 5'208.0 / 1e6);
    EXPECT_EQ(gpu.last_ms("edges"), 52.0 / 1e6); // 52.08 ns rounds to 52 ns
    EXPECT_EQ(gpu.last_ms("hud"), 0.0);          // a measured zero, not "unavailable"
    EXPECT_EQ(gpu.last_sum_ms(), (52'080.0 + 5'208.0 + 52.0) / 1e6);
    EXPECT_EQ(gpu.last_frame(), 0u);
}

TEST(GpuPassTimes, RoundsToTheNearestNanosecond) {
    GpuPassTimes gpu({"scene"}, 0.9, 64, true);
    const std::array<std::uint64_t, 2> one_tick = {0, 1};
    gpu.record(0, one_tick); // 0.9 ns: rounds to 1, does not truncate to 0
    EXPECT_EQ(gpu.stats("scene").last_ns(), 1);
    const std::array<std::uint64_t, 2> many = {0, 1'000'001};
    gpu.record(1, many); // 900'000.9 ns
    EXPECT_EQ(gpu.stats("scene").last_ns(), 900'001);
}

TEST(GpuPassTimes, MasksToValidBitsAndSurvivesACounterWrap) {
    constexpr std::uint64_t MASK36 = (std::uint64_t{1} << 36) - 1;
    EXPECT_EQ(GpuPassTimes::ticks_to_ns(MASK36 - 99, 50, MASK36, 1.0), 150.0); // wrapped
    // Bits above valid_bits are not part of the timestamp.
    const std::uint64_t garbage = std::uint64_t{0xABC} << 40;
    EXPECT_EQ(GpuPassTimes::ticks_to_ns(garbage | 1'000, 1'500, MASK36, 1.0), 500.0);
    EXPECT_EQ(GpuPassTimes::ticks_to_ns(~std::uint64_t{0} - 9, 10, ~std::uint64_t{0}, 1.0), 20.0);

    GpuPassTimes gpu({"scene"}, 1.0, 36, true);
    EXPECT_EQ(gpu.tick_mask(), MASK36);
    const std::array<std::uint64_t, 2> ticks = {MASK36 - 999'999, 1'000'000};
    gpu.record(0, ticks);
    EXPECT_EQ(gpu.last_ms("scene"), 2.0);
}

// Issue 13: a device frame the profiler never saw (a screenshot between App frames) shifts the
// slots; the frame stranded in the other slot is counted unavailable instead of being handed
// back out of order (which failed the increasing-order check and aborted).
TEST(GpuPassTimes, SkippedFrameIndicesStrandNoFrameOutOfOrder) {
    GpuPassTimes gpu({"scene"}, 1.0, 64, true);
    const std::array<std::uint64_t, 2> ticks = {0, 1000};
    EXPECT_EQ(gpu.begin_frame(1), std::nullopt);
    EXPECT_EQ(gpu.begin_frame(2), std::nullopt);
    // Frame 3 ran without this object (a screenshot).
    EXPECT_EQ(gpu.begin_frame(4), std::optional<std::uint64_t>(2));
    gpu.record(2, ticks);
    EXPECT_EQ(gpu.begin_frame(5), std::nullopt) << "frame 1 cannot follow frame 2";
    EXPECT_EQ(gpu.frames_unavailable(), 1u);
    EXPECT_EQ(gpu.begin_frame(6), std::optional<std::uint64_t>(4));
    gpu.record(4, ticks);
    EXPECT_EQ(gpu.frames_recorded(), 2u);
}

TEST(GpuPassTimes, NoTimestampSupportIsUnavailableNotZero) {
    for (const auto& gpu : {GpuPassTimes(PASSES, 1.0, 64, false),  // no support
                            GpuPassTimes(PASSES, 1.0, 0, true)}) { // queue with 0 valid bits
        EXPECT_FALSE(gpu.supported());
        EXPECT_FALSE(gpu.available());
        EXPECT_EQ(gpu.state(), GpuTimingState::Unsupported);
        EXPECT_FALSE(gpu.pass("scene").has_value());
        EXPECT_FALSE(gpu.pass_total("hud").has_value());
        EXPECT_TRUE(std::isnan(gpu.last_ms("scene")));
        EXPECT_TRUE(std::isnan(gpu.last_sum_ms()));
        EXPECT_FALSE(gpu.last_frame().has_value());
    }
    GpuPassTimes gpu(PASSES, 1.0, 64, false);
    EXPECT_FALSE(gpu.begin_frame(0).has_value()); // nothing to read, ever
    EXPECT_FALSE(gpu.begin_frame(5).has_value());
    EXPECT_EQ(ink::timing::to_string(gpu.state()), "unsupported");
}

TEST(GpuPassTimes, ResultsArriveForFrameNMinusTwo) {
    GpuPassTimes gpu({"scene"}, 1.0, 64, true); // two frames in flight
    EXPECT_EQ(gpu.state(), GpuTimingState::Pending);
    EXPECT_TRUE(std::isnan(gpu.last_ms("scene")));
    EXPECT_FALSE(gpu.begin_frame(0).has_value()); // slot 0 unused so far
    EXPECT_FALSE(gpu.begin_frame(1).has_value()); // slot 1 unused so far
    EXPECT_EQ(gpu.slot(0), 0u);
    EXPECT_EQ(gpu.slot(3), 1u);
    for (std::uint64_t n = 2; n < 100; ++n) {
        const auto done = gpu.begin_frame(n);
        ASSERT_TRUE(done.has_value());
        ASSERT_EQ(*done, n - 2);
        const std::array<std::uint64_t, 2> ticks = {0, (*done + 1) * 1'000};
        gpu.record(*done, ticks);
        ASSERT_EQ(gpu.latency_frames(), 2u);
        ASSERT_EQ(gpu.last_ms("scene"), static_cast<double>(*done + 1) / 1'000.0);
    }
    EXPECT_EQ(gpu.frames_recorded(), 98u);
    EXPECT_EQ(gpu.last_frame(), 97u);
    EXPECT_EQ(gpu.state(), GpuTimingState::Available);
}

TEST(GpuPassTimes, UnavailableFramesAreCountedAndLeaveTheStatisticsAlone) {
    GpuPassTimes gpu({"scene"}, 1.0, 64, true);
    gpu.record_unavailable(0);
    EXPECT_EQ(gpu.state(), GpuTimingState::Pending);
    EXPECT_FALSE(gpu.pass("scene").has_value());
    const std::array<std::uint64_t, 2> ticks = {0, 2'000'000};
    gpu.record(1, ticks);
    gpu.record_unavailable(2);
    EXPECT_EQ(gpu.frames_unavailable(), 2u);
    EXPECT_EQ(gpu.frames_recorded(), 1u);
    EXPECT_EQ(gpu.pass("scene")->frames, 1u);
    EXPECT_EQ(gpu.last_frame(), 1u);
    EXPECT_EQ(gpu.last_ms("scene"), 2.0);
}

TEST(GpuPassTimes, GarbageTimestampsDropTheWholeFrame) {
    GpuPassTimes gpu({"scene", "hud"}, 1.0, 64, true);
    const std::array<std::uint64_t, 4> good = {0, 1'000'000, 1'000'000, 1'500'000};
    gpu.record(0, good);
    // hud's end before its begin: an unwritten query, reads as ~2^64 ns.
    const std::array<std::uint64_t, 4> bad = {0, 3'000'000, 5'000'000, 4'000'000};
    gpu.record(1, bad);
    EXPECT_EQ(gpu.frames_unavailable(), 1u);
    EXPECT_EQ(gpu.pass("scene")->frames, 1u); // scene's good half was not added either
    EXPECT_EQ(gpu.last_ms("scene"), 1.0);
    EXPECT_EQ(gpu.last_frame(), 0u);
}

TEST(GpuPassTimes, PassStatisticsAreTheSameRollingWindowAsCpuFrames) {
    GpuPassTimes gpu({"scene", "edges"}, 1.0, 64, true, 240);
    FrameStats scene_reference(240);
    for (std::uint64_t n = 0; n < 300; ++n) {
        const std::uint64_t scene_ns = 2'000'000 + (n % 7) * 100'000;
        const std::array<std::uint64_t, 4> ticks = {10'000, 10'000 + scene_ns, 10'000 + scene_ns,
                                                    10'000 + scene_ns + 500'000};
        gpu.record(n, ticks);
        scene_reference.add_frame_ns(static_cast<std::int64_t>(scene_ns));
    }
    const auto w = gpu.pass("scene");
    ASSERT_TRUE(w.has_value());
    EXPECT_EQ(w->frames, 240u);
    EXPECT_EQ(w->elapsed_ns, scene_reference.window().elapsed_ns);
    EXPECT_EQ(w->p99_ms, scene_reference.window().p99_ms);
    EXPECT_EQ(w->p99_ms, 2.6);
    EXPECT_EQ(w->min_ms, 2.0);
    EXPECT_EQ(gpu.pass_total("scene")->frames, 300u);
    EXPECT_EQ(gpu.pass("edges")->max_ms, 0.5);
    EXPECT_EQ(gpu.pass("edges")->stddev_ms, 0.0);
    EXPECT_EQ(gpu.stats("edges").frame_count(), 300u);
}

TEST(GpuPassTimes, KnowsItsPasses) {
    const GpuPassTimes gpu(PASSES, 1.0, 64, true);
    EXPECT_TRUE(gpu.has_pass("outline"));
    EXPECT_FALSE(gpu.has_pass("bloom"));
    EXPECT_EQ(gpu.pass_names(), PASSES);
    EXPECT_EQ(gpu.frames_in_flight(), 2u);
    EXPECT_EQ(gpu.valid_bits(), 64u);
}

TEST(GpuPassTimesDeath, RejectsMisuse) {
    EXPECT_DEATH(GpuPassTimes({}, 1.0, 64, true), "no passes");
    EXPECT_DEATH(GpuPassTimes({"a", "a"}, 1.0, 64, true), "duplicate");
    EXPECT_DEATH(GpuPassTimes({"a"}, 0.0, 64, true), "timestampPeriod");
    EXPECT_DEATH(GpuPassTimes({"a"}, 1.0, 65, true), "above 64");
    GpuPassTimes gpu({"scene", "hud"}, 1.0, 64, true);
    const std::array<std::uint64_t, 2> short_ticks = {0, 1};
    EXPECT_DEATH(gpu.record(0, short_ticks), "a begin and an end tick per pass");
    EXPECT_DEATH((void)gpu.last_ms("bloom"), "no pass of that name");
    const std::array<std::uint64_t, 4> ticks = {0, 1, 1, 2};
    gpu.record(5, ticks);
    EXPECT_DEATH(gpu.record(5, ticks), "increasing order");
    EXPECT_DEATH(gpu.record_unavailable(4), "increasing order");
    GpuPassTimes begun({"scene"}, 1.0, 64, true);
    (void)begun.begin_frame(3);
    EXPECT_DEATH((void)begun.begin_frame(3), "increase");
    const std::array<std::uint64_t, 2> one = {0, 1};
    EXPECT_DEATH(begun.record(4, one), "never begun");
    GpuPassTimes unsupported({"scene"}, 1.0, 64, false);
    EXPECT_DEATH(unsupported.record(0, one), "no timestamp support");
}

} // namespace
