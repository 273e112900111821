#include <ink/timing/fixed_step.hpp>

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <set>

namespace {

using ink::timing::FixedStep;

constexpr std::int64_t MS = 1'000'000;

TEST(FixedStep, DefaultsTo64HzExactly) {
    const FixedStep step;
    EXPECT_EQ(step.step_ns(), 15'625'000);
    EXPECT_EQ(step.step_seconds(), 1.0 / 64.0); // exact in binary
    EXPECT_EQ(step.hz(), 64.0);
    EXPECT_EQ(step.max_steps(), 8);
    EXPECT_EQ(step.alpha(), 0.0);
}

TEST(FixedStep, AccumulatesExactlyAndInterpolates) {
    FixedStep step;
    EXPECT_EQ(step.advance(15'625'000), 1);
    EXPECT_EQ(step.alpha(), 0.0);
    EXPECT_EQ(step.advance(7'812'500), 0);
    EXPECT_EQ(step.alpha(), 0.5);
    EXPECT_EQ(step.advance(7'812'500 + 15'625'000), 2);
    EXPECT_EQ(step.alpha(), 0.0);
    EXPECT_EQ(step.advance(3'906'250), 0);
    EXPECT_EQ(step.alpha(), 0.25);
    EXPECT_EQ(step.total_steps(), 3u);
    EXPECT_EQ(step.last_steps(), 0);
}

TEST(FixedStep, ZeroLengthFramesStepNothing) {
    FixedStep step;
    step.advance(5 * MS);
    const double alpha = step.alpha();
    EXPECT_EQ(step.advance(0), 0);
    EXPECT_EQ(step.alpha(), alpha);
}

TEST(FixedStep, OtherRatesRoundTheStepToWholeNanoseconds) {
    const FixedStep fifty(50.0);
    EXPECT_EQ(fifty.step_ns(), 20 * MS);
    const FixedStep sixty(60.0, 4);
    EXPECT_EQ(sixty.step_ns(), 16'666'667);
    EXPECT_EQ(sixty.max_steps(), 4);
    EXPECT_NEAR(sixty.hz(), 60.0, 1e-5);
}

// A 60 Hz display as a game sees it: vsync every 16.667 ms, each frame's timestamp off by up
// to +-0.5 ms (scheduling), so frame times are 16.667 ms +- 1 ms.
template <class F>
void run_display(FixedStep& step, F&& on_steps) {
    std::mt19937_64 rng(2024);
    std::uniform_int_distribution<std::int64_t> jitter(-500'000, 500'000);
    std::int64_t prev = jitter(rng);
    for (std::int64_t i = 1; i <= 6'000; ++i) {
        const std::int64_t now = i * 16'666'667 + jitter(rng);
        on_steps(step.advance(now - prev));
        prev = now;
    }
}

TEST(FixedStep, At64HzA60HzDisplayAlwaysGetsOneOrTwoSteps) {
    FixedStep step;
    std::set<int> seen;
    run_display(step, [&](int n) { seen.insert(n); });
    EXPECT_EQ(seen, (std::set<int>{1, 2}));
}

TEST(FixedStep, At60HzTheSameDisplayAlternatesZeroAndTwoSteps) {
    // Why the default is not 60 Hz: the accumulator sits on the step boundary.
    FixedStep step(60.0);
    std::set<int> seen;
    int zero_then_two = 0;
    int prev = -1;
    run_display(step, [&](int n) {
        seen.insert(n);
        zero_then_two += prev == 0 && n == 2 ? 1 : 0;
        prev = n;
    });
    EXPECT_TRUE(seen.count(0) == 1 && seen.count(2) == 1);
    EXPECT_GT(zero_then_two, 100);
}

TEST(FixedStep, CapsStepsAndCountsTheDroppedBacklog) {
    FixedStep step(64.0, 8);
    step.advance(5 * MS);
    EXPECT_EQ(step.advance(1'000 * MS), 8);
    // 1005 ms = 64 steps + 5 ms: 8 run, 56 dropped, 5 ms kept.
    EXPECT_EQ(step.last_dropped_ns(), 56 * 15'625'000LL);
    EXPECT_EQ(step.accumulator_ns(), 5 * MS);
    EXPECT_EQ(step.capped_frames(), 1u);
    EXPECT_EQ(step.advance(16 * MS), 1);
    EXPECT_EQ(step.last_dropped_ns(), 0);
    EXPECT_EQ(step.capped_frames(), 1u);
}

TEST(FixedStep, ConservesTimeOverManyFrames) {
    FixedStep step(64.0, 3);
    std::mt19937_64 rng(5);
    std::int64_t fed = 0;
    for (int i = 0; i < 100'000; ++i) {
        const auto frame = static_cast<std::int64_t>(rng() % (80 * MS));
        fed += frame;
        const int n = step.advance(frame);
        ASSERT_GE(n, 0);
        ASSERT_LE(n, 3);
        ASSERT_GE(step.alpha(), 0.0);
        ASSERT_LT(step.alpha(), 1.0);
    }
    const auto stepped = static_cast<std::int64_t>(step.total_steps()) * step.step_ns();
    EXPECT_EQ(stepped + step.dropped_ns() + step.accumulator_ns(), fed);
    EXPECT_GT(step.capped_frames(), 0u);
}

TEST(FixedStep, ResetEmptiesTheAccumulator) {
    FixedStep step;
    step.advance(1'000 * MS);
    step.reset();
    EXPECT_EQ(step.accumulator_ns(), 0);
    EXPECT_EQ(step.total_steps(), 0u);
    EXPECT_EQ(step.dropped_ns(), 0);
    EXPECT_EQ(step.step_ns(), 15'625'000);
}

TEST(FixedStepDeath, RejectsMisuse) {
    EXPECT_DEATH(FixedStep(0.0), "rate");
    EXPECT_DEATH(FixedStep(-64.0), "rate");
    EXPECT_DEATH(FixedStep(64.0, 0), "max_steps");
    FixedStep step;
    EXPECT_DEATH(step.advance(-1), "negative");
}

} // namespace
