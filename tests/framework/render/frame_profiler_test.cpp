// FrameProfiler bookkeeping without a GPU: a ManualClock, synthetic completed timestamps and
// per-frame pass indices, checked against exact expected figures.
#include <ink/render/frame_profiler.hpp>
#include <ink/timing/clock.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

namespace {

using namespace ink;
using render::FrameProfiler;
using render::PassTimestamps;

constexpr std::uint32_t NONE = UINT32_MAX;

gpu::DeviceInfo timestamp_device(double period_ns = 1.0, std::uint32_t bits = 64) {
    gpu::DeviceInfo info;
    info.name = "test device";
    info.timestamps = true;
    info.timestamp_period_ns = period_ns;
    info.timestamp_valid_bits = bits;
    return info;
}

// Drives a profiler the way an app does, with ticks the test chooses for each frame.
struct Driver {
    timing::ManualClock clock{1'000'000};
    FrameProfiler profiler;
    // What the device would hand back at the next begin_frame() (one frame late per slot).
    std::vector<std::optional<gpu::CompletedTimestamps>> pending{std::nullopt, std::nullopt};
    std::uint64_t serial = 0;

    explicit Driver(const gpu::DeviceInfo& info,
                    std::vector<std::string> passes = {"scene", "composite", "hud"})
        : profiler(clock, info, std::move(passes)) {}

    // One frame: begin (collecting frame serial-2), record with `indices`, submit `ticks`.
    void frame(const PassTimestamps& indices, std::vector<std::uint64_t> ticks,
               std::int64_t record_ns = 2'000'000, std::int64_t gpu_wait_ns = 0,
               gpu::CommandStats stats = {}) {
        ++serial;
        clock.advance_ns(gpu_wait_ns); // the fence wait inside Device::begin_frame()
        const std::size_t slot = serial % 2;
        profiler.begin_frame(serial, std::exchange(pending[slot], std::nullopt));
        clock.advance_ns(record_ns);
        profiler.frame_recorded(indices, stats);
        clock.advance_ns(1'000'000); // submit + present
        profiler.end_frame();
        pending[slot] = gpu::CompletedTimestamps{serial, std::move(ticks)};
    }
};

TEST(FrameProfiler, GpuTimesOfFrameNArriveAtFrameNPlus2WithThatFramesPassIndices) {
    Driver d(timestamp_device());
    // Frame 1 writes scene, composite, hud in order; frame 2 has one extra timestamp first, so
    // every pass begins one index later: the mapping must be the one of the frame the ticks
    // belong to, not the latest one.
    d.frame({0, 2, 4}, {100, 1100, 1100, 1300, 1300, 1350});
    EXPECT_EQ(d.profiler.gpu().state(), timing::GpuTimingState::Pending);
    d.frame({1, 3, 5}, {0, 200, 2200, 2200, 2500, 2500, 2600});
    EXPECT_FALSE(d.profiler.last_gpu_sample().has_value());
    d.frame({0, 2, 4}, {0, 10, 10, 20, 20, 30});
    ASSERT_TRUE(d.profiler.last_gpu_sample().has_value());
    EXPECT_EQ(d.profiler.last_gpu_sample()->serial, 1u);
    EXPECT_EQ(d.profiler.gpu().last_ms("scene"), 1000 / 1e6);
    EXPECT_EQ(d.profiler.gpu().last_ms("composite"), 200 / 1e6);
    EXPECT_EQ(d.profiler.gpu().last_ms("hud"), 50 / 1e6);
    d.frame({0, 2, 4}, {0, 10, 10, 20, 20, 30});
    const auto& s = *d.profiler.last_gpu_sample();
    EXPECT_EQ(s.serial, 2u);
    EXPECT_EQ(s.pass_ns, (std::vector<std::int64_t>{2000, 300, 100}));
    EXPECT_EQ(s.sum_ns, 2400);
    EXPECT_EQ(d.profiler.gpu().latency_frames(), 2u);
}

TEST(FrameProfiler, InFlightSpanRunsFromRecordToTheFenceWaitOfFrameNPlus2) {
    Driver d(timestamp_device());
    const std::vector<std::uint64_t> ticks = {0, 10, 10, 20, 20, 30};
    d.frame({0, 2, 4}, ticks, 2'000'000, 0);
    d.frame({0, 2, 4}, ticks, 2'000'000, 0);
    // Frame 1 was recorded at +2 ms of its 3 ms frame; frame 2 took 3 ms; frame 3 waited
    // 5 ms on the fence before begin_frame() saw frame 1 complete.
    d.frame({0, 2, 4}, ticks, 2'000'000, 5'000'000);
    const auto& s = *d.profiler.last_gpu_sample();
    EXPECT_EQ(s.serial, 1u);
    EXPECT_EQ(s.in_flight_ns, 1'000'000 + 3'000'000 + 5'000'000);
    EXPECT_EQ(s.cpu_frame_ns, 3'000'000);
    EXPECT_EQ(s.cpu_busy_ns, 3'000'000);
    // Frames tile the timeline: frame 3's time includes its 5 ms fence wait.
    EXPECT_EQ(d.profiler.cpu().last_ns(), 8'000'000);
}

TEST(FrameProfiler, PassNotRunCountsZeroAndMissingResultsCountUnavailable) {
    Driver d(timestamp_device());
    d.frame({0, 2, NONE}, {0, 500, 500, 700}); // no overlay: no hud pass
    d.frame({0, 2, 4}, {0, 1, 1, 2, 2, 3});    // its results will be dropped below
    d.frame({0, 2, 4}, {0, 1, 1, 2});          // too few ticks for its indices
    d.pending[0].reset();                      // frame 2's results never arrive
    d.frame({0, 2, 4}, {0, 1, 1, 2, 2, 3});
    d.frame({0, 2, 4}, {0, 1, 1, 2, 2, 3});
    const timing::GpuPassTimes& gpu = d.profiler.gpu();
    EXPECT_EQ(gpu.frames_recorded(), 1u);
    EXPECT_EQ(gpu.frames_unavailable(), 2u);
    EXPECT_EQ(gpu.last_frame(), 1u);
    EXPECT_EQ(gpu.last_ms("hud"), 0.0) << "a pass the frame did not run took no GPU time";
    EXPECT_EQ(gpu.last_ms("scene"), 500 / 1e6);
}

TEST(FrameProfiler, ResultsOfAnotherFrameAreNotRecordedAsThisOne) {
    Driver d(timestamp_device());
    d.frame({0, 2, 4}, {0, 1, 1, 2, 2, 3});
    d.frame({0, 2, 4}, {0, 1, 1, 2, 2, 3});
    d.pending[1]->serial = 7; // a stale or foreign result in frame 1's slot
    d.frame({0, 2, 4}, {0, 1, 1, 2, 2, 3});
    EXPECT_EQ(d.profiler.gpu().frames_unavailable(), 1u);
    EXPECT_EQ(d.profiler.gpu().state(), timing::GpuTimingState::Pending);
    EXPECT_TRUE(std::isnan(d.profiler.gpu().last_ms("scene")));
}

TEST(FrameProfiler, TimesOnlyTheListedPassesWithThePeriodAndValidBits) {
    // 10 ns ticks, 8 valid bits: the composite pass wraps (250 -> 4 is 10 ticks).
    // Indices are per listed pass: composite's begin is tick 2, scene's tick 0.
    Driver d(timestamp_device(10.0, 8), {"composite", "scene"});
    d.frame({2, 0}, {0x100 + 10, 0x100 + 30, 250, 0x1000 + 4});
    d.frame({2, 0}, {0, 1, 1, 2});
    d.frame({2, 0}, {0, 1, 1, 2});
    const auto& s = *d.profiler.last_gpu_sample();
    EXPECT_EQ(s.pass_ns, (std::vector<std::int64_t>{100, 200})); // composite, then scene
    EXPECT_EQ(d.profiler.pass_names(), (std::vector<std::string>{"composite", "scene"}));
}

TEST(FrameProfiler, UnsupportedTimestampsStayUnavailableAndExportNull) {
    gpu::DeviceInfo info;
    info.name = "no timers";
    Driver d(info);
    for (int i = 0; i < 5; ++i) {
        d.frame({NONE, NONE, NONE}, {}, 1'000'000, 0, {3, 2, 4, 96});
    }
    EXPECT_EQ(d.profiler.gpu().state(), timing::GpuTimingState::Unsupported);
    EXPECT_FALSE(d.profiler.last_gpu_sample().has_value());
    const nlohmann::json j = d.profiler.to_json();
    EXPECT_EQ(j["device"], "no timers");
    EXPECT_TRUE(j["gpu"]["last_sum_ms"].is_null());
    EXPECT_TRUE(j["last_gpu_frame"].is_null());
    EXPECT_EQ(j["commands"]["draws"], 3);
    EXPECT_EQ(j["commands"]["triangles"], 96);
    EXPECT_EQ(j["commands"]["serial"], 5);
    EXPECT_EQ(j["cpu"]["window"]["frames"], 5);
    EXPECT_DOUBLE_EQ(j["cpu"]["window"]["mean_ms"].get<double>(), 2.0);
}

TEST(FrameProfiler, JsonBeforeAnyFrameHasNullsAndAfterFramesNumbers) {
    timing::ManualClock clock;
    FrameProfiler empty(clock, timestamp_device(), {"scene", "composite", "hud"});
    const nlohmann::json j0 = empty.to_json();
    EXPECT_TRUE(j0["commands"].is_null());
    EXPECT_TRUE(j0["cpu_last_busy_ms"].is_null());
    EXPECT_TRUE(j0["cpu"]["window"]["fps"].is_null());
    EXPECT_EQ(j0["gpu"]["state"], "pending");

    Driver d(timestamp_device());
    for (int i = 0; i < 4; ++i) {
        d.frame({0, 2, 4}, {0, 1000, 1000, 3000, 3000, 3500});
    }
    const nlohmann::json j = d.profiler; // ADL hook
    EXPECT_EQ(j["gpu"]["state"], "available");
    EXPECT_EQ(j["last_gpu_frame"]["serial"], 2);
    EXPECT_DOUBLE_EQ(j["last_gpu_frame"]["sum_ms"].get<double>(), 3500 / 1e6);
    EXPECT_DOUBLE_EQ(j["last_gpu_frame"]["cpu_frame_ms"].get<double>(), 3.0);
    EXPECT_NEAR(j["cpu"]["window"]["fps"].get<double>(), 1000.0 / 3.0, 1e-9);
}

} // namespace
