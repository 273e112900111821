#include <ink/timing/clock.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <limits>
#include <thread>

namespace {

using ink::timing::Clock;
using ink::timing::ManualClock;
using ink::timing::SteadyClock;

TEST(SteadyClock, NeverGoesBackwards) {
    const SteadyClock clock;
    std::int64_t prev = clock.now_ns();
    for (int i = 0; i < 100'000; ++i) {
        const std::int64_t now = clock.now_ns();
        ASSERT_GE(now, prev);
        prev = now;
    }
}

TEST(SteadyClock, MeasuresASleep) {
    const SteadyClock clock;
    const std::int64_t start = clock.now_ns();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    const std::int64_t elapsed = clock.now_ns() - start;
    EXPECT_GE(elapsed, 5'000'000);
    EXPECT_LT(elapsed, 5'000'000'000); // a sanity bound, not a timing assertion
}

TEST(SteadyClock, UsableThroughTheInterface) {
    const SteadyClock steady;
    const Clock& clock = steady;
    EXPECT_GT(clock.now_ns(), 0);
}

TEST(ManualClock, MovesOnlyWhenTold) {
    ManualClock clock(1'000);
    EXPECT_EQ(clock.now_ns(), 1'000);
    EXPECT_EQ(clock.now_ns(), 1'000);
    clock.advance_ns(10'000'000);
    EXPECT_EQ(clock.now_ns(), 10'001'000);
    clock.advance_ns(0);
    EXPECT_EQ(clock.now_ns(), 10'001'000);
    clock.set_ns(20'000'000);
    EXPECT_EQ(clock.now_ns(), 20'000'000);
    clock.set_ns(20'000'000); // same time is allowed
    EXPECT_EQ(clock.now_ns(), 20'000'000);
}

TEST(ManualClock, HoldsDaysOfNanosecondsExactly) {
    constexpr std::int64_t DAY_NS = 86'400LL * 1'000'000'000LL;
    ManualClock clock;
    for (int day = 0; day < 365; ++day) {
        clock.advance_ns(DAY_NS);
    }
    clock.advance_ns(1);
    EXPECT_EQ(clock.now_ns(), 365 * DAY_NS + 1);
}

TEST(ManualClockDeath, RefusesToGoBackwards) {
    ManualClock clock(100);
    EXPECT_DEATH(clock.advance_ns(-1), "cannot go backwards");
    EXPECT_DEATH(clock.set_ns(99), "cannot go backwards");
    EXPECT_DEATH(ManualClock(-5), "non-negative");
}

TEST(ManualClockDeath, RefusesToOverflow) {
    ManualClock clock(std::numeric_limits<std::int64_t>::max() - 10);
    EXPECT_DEATH(clock.advance_ns(11), "overflow");
}

} // namespace
