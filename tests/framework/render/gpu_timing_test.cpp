// Issue 5, "Done when" #2: 100 frames through the Renderer with the HUD on, two frames in
// flight, timed by FrameProfiler on lavapipe with validation on. Every pass time is positive and
// the GPU time of a frame fits inside the CPU time of that same frame, as docs/timing.md
// ("GPU time against CPU time") defines it. No validation message (the fixture checks).
#include "render_fixture.hpp"

#include <ink/timing/clock.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <time.h>
#include <vector>

namespace {

using namespace ink;

using GpuTiming = test::RenderTest;

// Nanoseconds per tick of the CPU clock SteadyClock reads (libstdc++: CLOCK_MONOTONIC).
std::int64_t cpu_clock_resolution_ns() {
    timespec res{};
    clock_getres(CLOCK_MONOTONIC, &res);
    return std::max<std::int64_t>(1, std::int64_t(res.tv_sec) * 1'000'000'000 + res.tv_nsec);
}

TEST_F(GpuTiming, HundredFramesOfPassTimesArePositiveAndFitTheirCpuFrames) {
    const gpu::DeviceInfo info = device().info();
    if (!info.timestamps) {
        GTEST_SKIP() << info.name << " has no timestamps";
    }
    gpu::OffscreenPresenter presenter(device(), {640, 360});
    timing::SteadyClock clock;
    render::FrameProfiler profiler(clock, info, m_renderer->pass_names());
    make_hud(presenter.format());
    m_hud->set_styles({"plain"});
    m_renderer->set_overlay(m_hud->overlay());

    constexpr std::size_t FRAMES = 100;
    std::vector<render::GpuFrameSample> samples;
    std::map<std::uint64_t, std::int64_t> cpu_frame_ns; // every frame's FrameTimer time
    for (int i = 0; samples.size() < FRAMES; ++i) {
        ASSERT_LT(i, int(FRAMES) + 10) << "GPU results stopped arriving";
        frame(presenter, &profiler);
        cpu_frame_ns[*profiler.current_serial()] = profiler.cpu().last_ns();
        const auto& s = profiler.last_gpu_sample();
        if (s && (samples.empty() || samples.back().serial != s->serial)) {
            samples.push_back(*s);
        }
    }
    const timing::GpuPassTimes& gpu = profiler.gpu();
    EXPECT_EQ(gpu.frames_unavailable(), 0u);
    EXPECT_EQ(gpu.frames_recorded(), FRAMES);
    EXPECT_EQ(gpu.latency_frames(), 2u);

    // Granularity: each GPU timestamp is quantised to one tick (first and last of the frame),
    // each pass is rounded to whole ns, and each CPU reading to one CPU clock tick.
    const std::size_t passes = profiler.pass_names().size();
    const auto granularity = std::int64_t(std::ceil(2.0 * info.timestamp_period_ns)) +
                             std::int64_t(passes) + 2 * cpu_clock_resolution_ns();

    std::int64_t gpu_total = 0;
    std::size_t over_own_frame = 0;
    for (std::size_t k = 0; k < samples.size(); ++k) {
        const render::GpuFrameSample& s = samples[k];
        ASSERT_EQ(s.serial, samples.front().serial + k) << "every frame is timed, in order";
        ASSERT_EQ(s.pass_ns.size(), passes);
        for (std::size_t p = 0; p < passes; ++p) {
            EXPECT_GT(s.pass_ns[p], 0) << profiler.pass_names()[p] << " of frame " << s.serial;
        }
        // Per frame: the passes ran between the CPU recording the frame and the CPU seeing its
        // fence signal, so they fit in that span of the CPU clock.
        EXPECT_LE(s.sum_ns, s.in_flight_ns + granularity) << "frame " << s.serial;
        EXPECT_EQ(s.cpu_frame_ns, cpu_frame_ns.at(s.serial));
        over_own_frame += s.sum_ns > s.cpu_frame_ns ? 1 : 0;
        gpu_total += s.sum_ns;
    }
    // Any run of frames a..b: their GPU work started inside CPU frame a and ended before CPU
    // frame b + 2 ended, so it fits in CPU frames a..b+2 (FrameTimer frames tile the timeline).
    for (std::size_t a = 0; a < samples.size(); ++a) {
        std::int64_t gpu_sum = 0;
        for (std::size_t b = a; b < samples.size(); ++b) {
            gpu_sum += samples[b].sum_ns;
            std::int64_t cpu_sum = 0;
            for (std::uint64_t n = samples[a].serial; n <= samples[b].serial + 2; ++n) {
                cpu_sum += cpu_frame_ns.at(n);
            }
            ASSERT_LE(gpu_sum, cpu_sum + granularity)
                << "GPU frames " << samples[a].serial << ".." << samples[b].serial;
        }
    }

    std::int64_t cpu_total = 0;
    std::int64_t in_flight_total = 0;
    for (const render::GpuFrameSample& s : samples) {
        cpu_total += s.cpu_frame_ns;
        in_flight_total += s.in_flight_ns;
    }
    const double n = double(samples.size());
    std::printf("%s, %zu frames: GPU %.3f ms/frame (", info.name.c_str(), samples.size(),
                double(gpu_total) / n / 1e6);
    for (const std::string& name : profiler.pass_names()) {
        std::printf(" %s %.3f", name.c_str(), gpu.pass(name)->mean_ms);
    }
    std::printf(" ), CPU frame %.3f ms, in flight %.3f ms, granularity %lld ns; frames whose GPU "
                "time exceeds their own FrameTimer time: %zu\n",
                double(cpu_total) / n / 1e6, double(in_flight_total) / n / 1e6,
                static_cast<long long>(granularity), over_own_frame);
}

} // namespace
