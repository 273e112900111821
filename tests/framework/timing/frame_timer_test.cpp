#include <ink/timing/clock.hpp>
#include <ink/timing/fixed_step.hpp>
#include <ink/timing/frame_timer.hpp>

#include <gtest/gtest.h>

#include <cstdint>

namespace {

using ink::timing::FixedStep;
using ink::timing::FrameSummary;
using ink::timing::FrameTimer;
using ink::timing::ManualClock;

constexpr std::int64_t MS = 1'000'000;

TEST(FrameTimer, ConstantTenMsThroughTheClock) {
    ManualClock clock;
    FrameTimer timer(clock);
    for (int i = 0; i < 100; ++i) {
        timer.begin_frame();
        clock.advance_ns(10 * MS);
        EXPECT_EQ(timer.end_frame(), 10 * MS);
    }
    const FrameSummary w = timer.stats().window();
    EXPECT_EQ(w.frames, 100u);
    EXPECT_EQ(w.fps, 100.0);
    EXPECT_EQ(w.p99_ms, 10.0);
    EXPECT_EQ(timer.frames(), 100u);
}

TEST(FrameTimer, FramesTileTheTimelineSoGapsAreCounted) {
    ManualClock clock(1'000 * MS);
    FrameTimer timer(clock);
    timer.begin_frame();
    clock.advance_ns(10 * MS);
    EXPECT_EQ(timer.end_frame(), 10 * MS); // the first frame starts at its begin_frame()
    clock.advance_ns(6 * MS);              // e.g. waiting for vsync after end_frame()
    timer.begin_frame();
    clock.advance_ns(4 * MS);
    EXPECT_EQ(timer.end_frame(), 10 * MS); // the gap belongs to the next frame
    EXPECT_EQ(timer.last_busy_ns(), 4 * MS);
    EXPECT_EQ(timer.last_end_ns(), 1'020 * MS);
    const FrameSummary t = timer.stats().total();
    EXPECT_EQ(t.elapsed_ns, 20 * MS); // = clock span from the first begin to the last end
    EXPECT_EQ(t.fps, 100.0);
}

TEST(FrameTimer, FirstFrameAndZeroLengthFrames) {
    ManualClock clock;
    FrameTimer timer(clock);
    EXPECT_EQ(timer.frames(), 0u);
    EXPECT_EQ(timer.last_ns(), 0);
    EXPECT_EQ(timer.stats().window().frames, 0u);
    EXPECT_FALSE(timer.in_frame());
    timer.begin_frame();
    EXPECT_TRUE(timer.in_frame());
    EXPECT_EQ(timer.end_frame(), 0); // the clock did not move
    timer.begin_frame();
    EXPECT_EQ(timer.end_frame(), 0);
    const FrameSummary w = timer.stats().window();
    EXPECT_EQ(w.frames, 2u);
    EXPECT_EQ(w.fps, 0.0);
    EXPECT_EQ(w.max_ms, 0.0);
}

TEST(FrameTimer, WorksDaysIntoTheClocksRange) {
    constexpr std::int64_t DAYS_200 = 200LL * 86'400 * 1'000'000'000LL;
    ManualClock clock(DAYS_200);
    FrameTimer timer(clock);
    for (int i = 0; i < 10; ++i) {
        timer.begin_frame();
        clock.advance_ns(16'666'667);
        EXPECT_EQ(timer.end_frame(), 16'666'667);
    }
    EXPECT_EQ(timer.stats().total().elapsed_ns, 166'666'670);
}

// The pause case, end to end: 99 frames of 10 ms and a 1 s pause, measured by the timer
// and fed to the fixed-step accumulator.
TEST(FrameTimer, PauseIsReportedHonestlyWhileFixedStepCapsItsSteps) {
    ManualClock clock;
    FrameTimer timer(clock, 100);
    FixedStep step; // 64 Hz, at most 8 steps
    int steps_before_pause = 0;
    for (int i = 0; i < 99; ++i) {
        timer.begin_frame();
        clock.advance_ns(10 * MS);
        const int n = step.advance(timer.end_frame());
        EXPECT_LE(n, 1); // 10 ms frames against a 15.625 ms step: 0 or 1
        steps_before_pause += n;
    }
    EXPECT_EQ(step.capped_frames(), 0u);
    // 990 ms = 63 steps of 15.625 ms + 5.625 ms left over.
    EXPECT_EQ(steps_before_pause, 63);
    EXPECT_EQ(step.accumulator_ns(), 5'625'000);
    const double alpha_before = step.alpha();

    timer.begin_frame();
    clock.advance_ns(1'000 * MS); // the window was minimised
    const std::int64_t pause = timer.end_frame();
    EXPECT_EQ(pause, 1'000 * MS);
    const int n = step.advance(pause);

    // The accumulator caps: 8 steps instead of 64, the rest of the backlog dropped and counted,
    // the fraction of a step kept so rendering does not jump.
    EXPECT_EQ(n, 8);
    EXPECT_EQ(step.capped_frames(), 1u);
    EXPECT_EQ(step.last_dropped_ns(), 56 * 15'625'000LL);
    EXPECT_EQ(step.dropped_ns(), 875 * MS);
    EXPECT_EQ(step.alpha(), alpha_before);

    // The statistics do not hide the pause.
    const FrameSummary w = timer.stats().window();
    EXPECT_EQ(w.max_ms, 1'000.0);
    EXPECT_NEAR(w.fps, 100.0 / 1.99, 1e-9);
    EXPECT_EQ(w.p99_ms, 10.0);
    EXPECT_EQ(w.over_budget, 1u);

    // Normal frames afterwards step normally again: no spiral of death.
    timer.begin_frame();
    clock.advance_ns(16 * MS);
    EXPECT_EQ(step.advance(timer.end_frame()), 1);
}

TEST(FrameTimerDeath, RejectsUnpairedCalls) {
    ManualClock clock;
    FrameTimer timer(clock);
    EXPECT_DEATH((void)timer.end_frame(), "no frame begun");
    timer.begin_frame();
    EXPECT_DEATH(timer.begin_frame(), "not ended");
}

} // namespace
