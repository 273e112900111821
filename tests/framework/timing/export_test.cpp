#include <ink/timing/export.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>

namespace {

using ink::timing::FixedStep;
using ink::timing::FrameStats;
using ink::timing::GpuPassTimes;

constexpr std::int64_t MS = 1'000'000;

TEST(TimingJson, SummaryCarriesEveryFigure) {
    FrameStats stats(100);
    for (int i = 0; i < 99; ++i) {
        stats.add_frame_ns(10 * MS);
    }
    stats.add_frame_ns(1'000 * MS);
    // Through text and back, as the capture tool will read it.
    const nlohmann::json j = nlohmann::json::parse(ink::timing::to_json(stats.window()).dump());
    EXPECT_EQ(j.at("frames").get<int>(), 100);
    EXPECT_EQ(j.at("elapsed_ns").get<std::int64_t>(), 1'990 * MS);
    EXPECT_EQ(j.at("elapsed_ms").get<double>(), 1'990.0);
    EXPECT_NEAR(j.at("fps").get<double>(), 100.0 / 1.99, 1e-9);
    EXPECT_EQ(j.at("min_ms").get<double>(), 10.0);
    EXPECT_EQ(j.at("median_ms").get<double>(), 10.0);
    EXPECT_EQ(j.at("p95_ms").get<double>(), 10.0);
    EXPECT_EQ(j.at("p99_ms").get<double>(), 10.0);
    EXPECT_EQ(j.at("max_ms").get<double>(), 1'000.0);
    EXPECT_NEAR(j.at("mean_ms").get<double>(), 19.9, 1e-12);
    EXPECT_GT(j.at("stddev_ms").get<double>(), 98.0);
    EXPECT_EQ(j.at("over_budget").get<int>(), 1);
    EXPECT_EQ(j.at("budget_ms").get<double>(), 16.67);
    EXPECT_TRUE(j.at("exact_percentiles").get<bool>());
    EXPECT_EQ(j.size(), 14u);
}

TEST(TimingJson, MissingFiguresAreNullNotZero) {
    FrameStats stats;
    nlohmann::json j = ink::timing::to_json(stats.window());
    EXPECT_EQ(j.at("frames").get<int>(), 0);
    for (const char* key :
         {"min_ms", "mean_ms", "median_ms", "p95_ms", "p99_ms", "max_ms", "stddev_ms", "fps"}) {
        EXPECT_TRUE(j.at(key).is_null()) << key;
    }
    stats.add_frame_ns(0); // a frame, but no elapsed time: FPS undefined
    j = ink::timing::to_json(stats.window());
    EXPECT_TRUE(j.at("fps").is_null());
    EXPECT_EQ(j.at("max_ms").get<double>(), 0.0);
}

TEST(TimingJson, FrameStatsHasWindowAndTotal) {
    FrameStats stats(2);
    for (int i = 0; i < 3; ++i) {
        stats.add_frame_ns(20 * MS);
    }
    const nlohmann::json j = stats; // through the ADL hook
    EXPECT_EQ(j.at("window_frames").get<int>(), 2);
    EXPECT_EQ(j.at("window").at("frames").get<int>(), 2);
    EXPECT_EQ(j.at("total").at("frames").get<int>(), 3);
    EXPECT_EQ(j.at("total").at("fps").get<double>(), 50.0);
    EXPECT_EQ(j.at("budget_ms").get<double>(), 16.67);
}

TEST(TimingJson, GpuTimesReportStateAndPasses) {
    GpuPassTimes gpu({"scene", "hud"}, 1.0, 64, true);
    nlohmann::json j = ink::timing::to_json(gpu);
    EXPECT_EQ(j.at("state").get<std::string>(), "pending");
    EXPECT_TRUE(j.at("last_frame").is_null());
    EXPECT_TRUE(j.at("passes").at(0).at("last_ms").is_null());
    EXPECT_TRUE(j.at("passes").at(0).at("window").is_null());

    const std::array<std::uint64_t, 4> ticks = {0, 3'000'000, 3'000'000, 3'250'000};
    gpu.record(7, ticks);
    j = nlohmann::json::parse(ink::timing::to_json(gpu).dump());
    EXPECT_EQ(j.at("state").get<std::string>(), "available");
    EXPECT_EQ(j.at("last_frame").get<int>(), 7);
    EXPECT_EQ(j.at("frames_recorded").get<int>(), 1);
    EXPECT_EQ(j.at("last_sum_ms").get<double>(), 3.25);
    ASSERT_EQ(j.at("passes").size(), 2u);
    EXPECT_EQ(j.at("passes").at(0).at("name").get<std::string>(), "scene");
    EXPECT_EQ(j.at("passes").at(0).at("last_ms").get<double>(), 3.0);
    EXPECT_EQ(j.at("passes").at(1).at("window").at("max_ms").get<double>(), 0.25);
    EXPECT_EQ(j.at("passes").at(1).at("total").at("frames").get<int>(), 1);
}

TEST(TimingJson, UnsupportedGpuIsNullEverywhere) {
    const GpuPassTimes gpu({"scene"}, 1.0, 0, true);
    const nlohmann::json j = gpu;
    EXPECT_EQ(j.at("state").get<std::string>(), "unsupported");
    EXPECT_FALSE(j.at("supported").get<bool>());
    EXPECT_TRUE(j.at("timestamp_period_ns").is_null());
    EXPECT_TRUE(j.at("last_sum_ms").is_null());
    EXPECT_TRUE(j.at("passes").at(0).at("last_ms").is_null());
    EXPECT_TRUE(j.at("passes").at(0).at("total").is_null());
}

TEST(TimingJson, FixedStepCounters) {
    FixedStep step;
    step.advance(1'000 * MS);
    const nlohmann::json j = step;
    EXPECT_EQ(j.at("hz").get<double>(), 64.0);
    EXPECT_EQ(j.at("step_ns").get<std::int64_t>(), 15'625'000);
    EXPECT_EQ(j.at("max_steps").get<int>(), 8);
    EXPECT_EQ(j.at("total_steps").get<int>(), 8);
    EXPECT_EQ(j.at("capped_frames").get<int>(), 1);
    EXPECT_EQ(j.at("dropped_ns").get<std::int64_t>(), 875 * MS);
    EXPECT_EQ(j.at("alpha").get<double>(), 0.0);
}

} // namespace
