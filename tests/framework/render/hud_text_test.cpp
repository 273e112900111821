// The HUD's text without a GPU: what each line says for known figures, "n/a" where a figure
// does not exist, and the figures a FrameProfiler hands the HUD.
#include "hud_figures.hpp"

#include <ink/render/frame_profiler.hpp>
#include <ink/render/hud.hpp>
#include <ink/timing/clock.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace {

using namespace ink;
using render::HudFigures;
using render::HudLineKind;

constexpr double NaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string> texts(const HudFigures& f) {
    std::vector<std::string> out;
    for (const render::HudLine& l : render::hud_lines(f)) {
        out.push_back(l.text);
    }
    return out;
}

TEST(HudText, KnownFiguresGiveTheseLines) {
    const std::vector<std::string> expected = {
        "llvmpipe (LLVM 15.0.6, 256 bits)",
        "style  plain, cel-hsl",
        "FPS       59.9  (240 frames)",
        "frame  mean 16.68 ms  p99 18.26 ms",
        "GPU ms         last    mean  frame 1234 (-2)",
        "  scene       1.234   1.200",
        "  composite   0.250   0.245",
        "  hud         0.050   0.051",
        "  total       1.534   1.496",
        "draws  12 (hud 1)  triangles 123456",
        "binds  pipeline 3  descriptor 14",
    };
    EXPECT_EQ(texts(test::known_hud_figures()), expected);
}

TEST(HudText, ColumnsOfThePassTableLineUp) {
    const auto lines = texts(test::known_hud_figures());
    const std::size_t header = lines[4].find("last") + 4;
    for (std::size_t i = 5; i <= 8; ++i) {
        EXPECT_EQ(lines[i].find_first_of("0123456789") + 5, header) << lines[i];
    }
}

TEST(HudText, MissingFiguresShowNotApplicableNeverZero) {
    HudFigures f = test::known_hud_figures();
    f.styles.clear();
    f.frames = 0;
    f.fps = 0.0;
    f.gpu_state = timing::GpuTimingState::Pending;
    for (auto& p : f.passes) {
        p.last_ms = NaN;
        p.mean_ms = NaN;
    }
    f.commands_frame.reset();
    const auto lines = render::hud_lines(f);
    const std::vector<std::string> expected = {
        "llvmpipe (LLVM 15.0.6, 256 bits)",
        "FPS        n/a",
        "frame  n/a",
        "GPU ms  n/a (waiting for frame N-2)",
        "  scene         n/a     n/a",
        "  composite     n/a     n/a",
        "  hud           n/a     n/a",
        "  total         n/a     n/a",
        "draws  n/a",
    };
    ASSERT_EQ(lines.size(), expected.size());
    for (std::size_t i = 0; i < lines.size(); ++i) {
        EXPECT_EQ(lines[i].text, expected[i]);
        EXPECT_EQ(lines[i].text.find("0.000"), std::string::npos);
    }
    EXPECT_EQ(lines[0].kind, HudLineKind::Heading);
    for (std::size_t i = 1; i < lines.size(); ++i) {
        EXPECT_EQ(lines[i].kind, HudLineKind::Unavailable) << lines[i].text;
    }
    f.gpu_state = timing::GpuTimingState::Unsupported;
    EXPECT_EQ(texts(f)[3], "GPU ms  n/a (no timestamps on this device)");
}

TEST(HudText, OnePassUnavailableMakesTheTotalUnavailable) {
    HudFigures f = test::known_hud_figures();
    f.passes[2].last_ms = NaN;
    const auto lines = texts(f);
    EXPECT_EQ(lines[7], "  hud           n/a   0.051");
    EXPECT_EQ(lines[8], "  total         n/a   1.496");
}

TEST(HudText, FiguresFromAProfilerAreItsWindowAndNewestGpuFrame) {
    timing::ManualClock clock;
    gpu::DeviceInfo info;
    info.name = "test device";
    info.timestamps = true;
    info.timestamp_period_ns = 1.0;
    info.timestamp_valid_bits = 64;
    render::FrameProfiler profiler(clock, info, {"scene", "composite", "hud"});
    std::vector<std::optional<gpu::CompletedTimestamps>> pending(2);
    for (std::uint64_t serial = 1; serial <= 10; ++serial) {
        profiler.begin_frame(serial, std::exchange(pending[serial % 2], std::nullopt));
        profiler.frame_recorded({0, 2, 4}, {2, 2, 3, 5000});
        clock.advance_ns(10'000'000); // constant 10 ms frames
        profiler.end_frame();
        const std::uint64_t scene_ns = 1'000'000 * serial; // frame k's scene takes k ms
        pending[serial % 2] = gpu::CompletedTimestamps{
            serial,
            {0, scene_ns, scene_ns, scene_ns + 500'000, scene_ns + 500'000, scene_ns + 600'000}};
    }
    const HudFigures f = render::hud_figures(profiler);
    EXPECT_EQ(f.device, "test device");
    EXPECT_EQ(f.frames, 10u);
    EXPECT_DOUBLE_EQ(f.fps, 100.0);
    EXPECT_DOUBLE_EQ(f.mean_ms, 10.0);
    EXPECT_DOUBLE_EQ(f.p99_ms, 10.0);
    EXPECT_EQ(f.gpu_state, timing::GpuTimingState::Available);
    EXPECT_EQ(f.gpu_frame, 8u) << "frame 10 collected frame 8's results";
    EXPECT_EQ(f.gpu_latency, 2u);
    ASSERT_EQ(f.passes.size(), 3u);
    EXPECT_EQ(f.passes[0].name, "scene");
    EXPECT_DOUBLE_EQ(f.passes[0].last_ms, 8.0);
    EXPECT_DOUBLE_EQ(f.passes[0].mean_ms, 4.5); // frames 1..8: (1 + ... + 8) / 8
    EXPECT_DOUBLE_EQ(f.passes[1].last_ms, 0.5);
    EXPECT_DOUBLE_EQ(f.passes[2].mean_ms, 0.1);
    EXPECT_EQ(f.commands_frame, 10u);
    EXPECT_EQ(f.commands.draws, 2u);
    EXPECT_EQ(f.commands.triangles, 5000u);
    const auto lines = texts(f);
    EXPECT_NE(std::find(lines.begin(), lines.end(), "FPS      100.0  (10 frames)"), lines.end());
    EXPECT_NE(std::find(lines.begin(), lines.end(), "frame  mean 10.00 ms  p99 10.00 ms"),
              lines.end());
}

} // namespace
