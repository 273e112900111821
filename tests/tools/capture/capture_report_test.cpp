// Unit tests of inkwell-capture's pieces: statistics, ratios, report writers, the report folder,
// the camera path and the CPU text labels. No GPU.
#include "camera_path.hpp"
#include "report_data.hpp"
#include "report_folder.hpp"
#include "statistics.hpp"
#include "svg_charts.hpp"

#include <ink/tools/text.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace {

using namespace ink;
using namespace ink::capture;
namespace fs = std::filesystem;

// A capture of `styles` with frame times given per style and round (ms, whole).
CaptureResult synthetic(const std::vector<std::string>& styles,
                        const std::vector<std::vector<std::vector<int>>>& ms) {
    CaptureResult r;
    r.styles = styles;
    r.options.rounds = static_cast<int>(ms.front().size());
    r.options.frames = static_cast<int>(ms.front().front().size());
    r.passes = {"scene", "composite"};
    for (std::size_t round = 0; round < ms.front().size(); ++round) {
        for (std::size_t s = 0; s < styles.size(); ++s) {
            for (std::size_t f = 0; f < ms[s][round].size(); ++f) {
                FrameRecord rec;
                rec.style = static_cast<std::uint32_t>(s);
                rec.round = static_cast<std::uint32_t>(round);
                rec.frame = static_cast<std::uint32_t>(f);
                rec.cpu_ns = std::int64_t{ms[s][round][f]} * 1000000;
                rec.gpu_valid = f % 2 == 0;
                if (rec.gpu_valid) {
                    rec.gpu_ns = {rec.cpu_ns / 2, 1000};
                }
                rec.draws = 10;
                rec.pipeline_binds = 1 + static_cast<std::uint32_t>(f % 2);
                r.frames.push_back(rec);
            }
        }
    }
    r.screenshots.resize(styles.size());
    return r;
}

TEST(CaptureStatistics, SummaryUsesTheTimingDefinitions) {
    const std::vector<std::int64_t> ns = {40, 10, 30, 20};
    const timing::FrameSummary s = summarize(ns);
    EXPECT_EQ(s.frames, 4u);
    EXPECT_EQ(s.elapsed_ns, 100);
    EXPECT_DOUBLE_EQ(s.median_ms, 20e-6) << "nearest rank: the lower middle value";
    EXPECT_DOUBLE_EQ(s.min_ms, 10e-6);
    EXPECT_DOUBLE_EQ(s.max_ms, 40e-6);
    EXPECT_DOUBLE_EQ(s.p95_ms, 40e-6);
    EXPECT_DOUBLE_EQ(s.fps, 4.0 / 100e-9) << "frames / elapsed";
    EXPECT_EQ(summarize({}).frames, 0u);
}

TEST(CaptureStatistics, RatiosArePerRoundMediansOverPlainsInTheSameRound) {
    // Round 2 is twice as slow for everyone (a noisy machine): the ratios do not move.
    const CaptureResult r =
        synthetic({"plain", "cel-hsl"}, {{{10, 10, 11}, {20, 20, 22}, {10, 12, 10}},
                                         {{15, 15, 16}, {30, 30, 32}, {16, 17, 18}}});
    const std::vector<StyleStats> stats = compute_stats(r);
    ASSERT_EQ(stats.size(), 2u);
    ASSERT_TRUE(stats[0].ratio && stats[1].ratio);
    EXPECT_EQ(stats[0].ratio->median, 1.0);
    EXPECT_EQ(stats[0].ratio->min, 1.0);
    EXPECT_EQ(stats[0].ratio->max, 1.0);
    ASSERT_EQ(stats[1].ratio->rounds.size(), 3u);
    EXPECT_DOUBLE_EQ(stats[1].ratio->rounds[0], 1.5);
    EXPECT_DOUBLE_EQ(stats[1].ratio->rounds[1], 1.5);
    EXPECT_DOUBLE_EQ(stats[1].ratio->rounds[2], 1.7);
    EXPECT_DOUBLE_EQ(stats[1].ratio->median, 1.5);
    EXPECT_DOUBLE_EQ(stats[1].ratio->min, 1.5);
    EXPECT_DOUBLE_EQ(stats[1].ratio->max, 1.7);
    EXPECT_EQ(stats[1].cpu.frames, 9u);
    EXPECT_EQ(stats[1].gpu_frames, 6u) << "frames without GPU times are left out";
    EXPECT_EQ(stats[1].pipeline_binds.min, 1u);
    EXPECT_EQ(stats[1].pipeline_binds.max, 2u);
}

TEST(CaptureStatistics, OutlinedSegmentsHaveARatioToTheSameStyleWithoutOutline) {
    // Segments as --outline none,hull names them; cel-hsl+edges has no cel-hsl to compare with.
    const CaptureResult r =
        synthetic({"plain", "plain+hull", "cel-rgb", "cel-rgb+hull", "cel-hsl+edges"},
                  {{{10, 10}, {20, 20}},
                   {{12, 12}, {30, 30}},
                   {{20, 20}, {10, 10}},
                   {{25, 25}, {11, 11}},
                   {{40, 40}, {40, 40}}});
    const std::vector<StyleStats> stats = compute_stats(r);
    EXPECT_FALSE(stats[0].outline_ratio) << "no outline: nothing to compare with";
    ASSERT_TRUE(stats[1].outline_ratio);
    EXPECT_DOUBLE_EQ(stats[1].outline_ratio->rounds[0], 1.2);
    EXPECT_DOUBLE_EQ(stats[1].outline_ratio->rounds[1], 1.5);
    EXPECT_DOUBLE_EQ(stats[1].outline_ratio->max, 1.5);
    ASSERT_TRUE(stats[3].outline_ratio);
    EXPECT_DOUBLE_EQ(stats[3].outline_ratio->rounds[0], 1.25) << "to cel-rgb, not to plain";
    EXPECT_DOUBLE_EQ(stats[3].outline_ratio->rounds[1], 1.1);
    EXPECT_DOUBLE_EQ(stats[3].ratio->rounds[0], 2.5) << "the ratio to plain stays";
    EXPECT_FALSE(stats[4].outline_ratio) << "cel-hsl was not captured";
    const auto j = report_json(r, stats);
    EXPECT_TRUE(j["styles"][0]["ratio_to_no_outline"].is_null());
    EXPECT_DOUBLE_EQ(j["styles"][3]["ratio_to_no_outline"]["median"].get<double>(), 1.1);
    EXPECT_DOUBLE_EQ(j["styles"][3]["rounds"][0]["ratio_to_no_outline"].get<double>(), 1.25);
    EXPECT_FALSE(j["styles"][0]["rounds"][0].contains("ratio_to_no_outline"));
    EXPECT_NE(report_html(r, stats, {}).find("Relative to no outline"), std::string::npos);
    EXPECT_EQ(report_html(synthetic({"plain"}, {{{10}}}),
                          compute_stats(synthetic({"plain"}, {{{10}}})), {})
                  .find("Relative to no outline"),
              std::string::npos)
        << "no column without outlined segments";
}

TEST(CaptureStatistics, NoPlainNoRatios) {
    const CaptureResult r = synthetic({"cel-rgb", "cel-hsl"}, {{{10, 11}}, {{12, 13}}});
    for (const StyleStats& s : compute_stats(r)) {
        EXPECT_FALSE(s.ratio.has_value());
    }
    const auto j = report_json(r, compute_stats(r));
    EXPECT_TRUE(j["baseline"].is_null());
    EXPECT_TRUE(j["styles"][0]["ratio_to_plain"].is_null());
    EXPECT_NE(j["baseline_note"].get<std::string>().find("plain"), std::string::npos);
    EXPECT_EQ(report_html(r, compute_stats(r), {}).find("<rect"), std::string::npos)
        << "no ratio bars without plain";
}

TEST(CaptureReport, CsvHasOneRowPerFrameWithEmptyGpuCellsWhenUnavailable) {
    const CaptureResult r = synthetic({"plain"}, {{{10, 11}}});
    const std::string csv = report_csv(r);
    EXPECT_EQ(csv, "style,round,frame,cpu_ms,gpu_scene_ms,gpu_composite_ms,draws,pipeline_binds\n"
                   "plain,0,0,10.000000,5.000000,0.001000,10,1\n"
                   "plain,0,1,11.000000,,,10,2\n");
}

TEST(CaptureReport, FormatsAndEncodes) {
    EXPECT_EQ(format_ms(1), "0.000001");
    EXPECT_EQ(format_ms(12345678901), "12345.678901");
    EXPECT_EQ(base64(""), "");
    EXPECT_EQ(base64("f"), "Zg==");
    EXPECT_EQ(base64("fo"), "Zm8=");
    EXPECT_EQ(base64("foo"), "Zm9v");
    EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
    EXPECT_EQ(screenshot_name("cel-hsl"), "screenshot-cel-hsl.png");
    EXPECT_EQ(screenshot_name("cel/hsl+hull"), "screenshot-cel_hsl_hull.png");
    EXPECT_EQ(escape("<a & 'b'>"), "&lt;a &amp; &#39;b&#39;&gt;");
}

TEST(CaptureReport, NiceTicksCoverTheRange) {
    EXPECT_EQ(nice_ticks(10.0), (std::vector<double>{0, 2, 4, 6, 8, 10}));
    const auto t = nice_ticks(37.0);
    EXPECT_EQ(t.front(), 0.0);
    EXPECT_GE(t.back(), 37.0);
    EXPECT_LE(t.size(), 9u);
    EXPECT_GE(nice_ticks(0.0).back(), 1.0) << "an empty chart still has an axis";
}

TEST(CaptureReport, JsonHasTheDocumentedFields) {
    CaptureResult r = synthetic({"plain", "cel-rgb"}, {{{10, 12}}, {{11, 13}}});
    r.date_utc = "2025-01-01T00:00:00Z";
    r.command_line = "inkwell-capture --out x";
    const auto j = report_json(r, compute_stats(r));
    for (const char* k : {"inkwell_capture", "date", "command_line", "device", "malloc_tuning",
                          "resolution", "scene", "settings", "camera", "pipelines", "styles"}) {
        EXPECT_TRUE(j.contains(k)) << k;
    }
    for (const char* k : {"styles", "outlines", "outline_width", "outline_color", "edges"}) {
        EXPECT_TRUE(j["settings"].contains(k)) << k;
    }
    const auto& s = j["styles"][1];
    for (const char* k :
         {"name", "frames", "cpu_ms", "fps", "gpu_ms", "ratio_to_plain", "ratio_to_no_outline",
          "draws", "pipeline_binds", "rounds", "screenshot"}) {
        EXPECT_TRUE(s.contains(k)) << k;
    }
    for (const char* k : {"min", "mean", "median", "p95", "p99", "max"}) {
        EXPECT_TRUE(s["cpu_ms"].contains(k)) << k;
    }
    EXPECT_TRUE(s["gpu_ms"].contains("scene"));
    EXPECT_TRUE(s["gpu_ms"].contains("composite"));
    EXPECT_TRUE(s["gpu_ms"].contains("total"));
}

TEST(CaptureReportFolder, MovesReportJsonLastAndCleansUp) {
    const fs::path dir = fs::temp_directory_path() / "inkwell-capture-unit-folder";
    fs::remove_all(dir);
    {
        auto folder = ReportFolder::open(dir);
        ASSERT_TRUE(folder) << folder.error().message;
        EXPECT_TRUE(fs::is_directory(folder->temp()));
        ASSERT_TRUE(folder->write("report.json", "{}"));
        ASSERT_TRUE(folder->write("report.csv", "x"));
        // Not committed: the temporaries and the folder it created go.
    }
    EXPECT_FALSE(fs::exists(dir));
    {
        auto folder = ReportFolder::open(dir);
        ASSERT_TRUE(folder);
        ASSERT_TRUE(folder->write("report.json", "{}"));
        ASSERT_TRUE(folder->write("report.csv", "x"));
        ASSERT_TRUE(folder->commit({"report.json", "report.csv"}));
    }
    EXPECT_TRUE(fs::is_regular_file(dir / "report.json"));
    EXPECT_TRUE(fs::is_regular_file(dir / "report.csv"));
    std::size_t entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) {
        ++entries;
    }
    EXPECT_EQ(entries, 2u) << "no temporary folder left";
    fs::remove_all(dir);

    const fs::path file = fs::temp_directory_path() / "inkwell-capture-unit-file";
    std::ofstream(file) << "x";
    auto bad = ReportFolder::open(file);
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().exit_code(), 2);
    EXPECT_NE(bad.error().message.find(file.string()), std::string::npos);
    fs::remove(file);
}

TEST(CaptureCameraPath, FrameZeroOfSeedZeroIsTheLevelView) {
    const glm::vec3 eye(6.5f, 4.2f, 9.0f);
    const glm::vec3 target(0.0f, 0.9f, 0.0f);
    const CameraPath path = make_orbit(eye, target, 300, 0);
    EXPECT_LT(glm::length(eye_at(path, 0) - eye), 1e-4f);
    EXPECT_LT(glm::length(eye_at(path, 300) - eye), 1e-4f) << "one turn per period";
    EXPECT_NEAR(eye_at(path, 150).y, eye.y, 1e-5f) << "the height stays";
    EXPECT_NEAR(glm::length(eye_at(path, 150) - target), glm::length(eye - target), 1e-4f);
    EXPECT_GT(glm::length(eye_at(make_orbit(eye, target, 300, 1), 0) - eye), 1.0f);
    EXPECT_EQ(orbit_phase(5), orbit_phase(5));
    const scene::Transform t = camera_transform(path, 0);
    // The camera looks down its -Z axis, at the target.
    const glm::vec3 forward = t.rotation * glm::vec3(0.0f, 0.0f, -1.0f);
    EXPECT_GT(glm::dot(glm::normalize(forward), glm::normalize(target - eye)), 0.9999f);
}

TEST(CaptureCameraPath, AWalkIsSampledEvenlyAndTheSeedMovesItsStart) {
    std::vector<scene::Transform> eyes(100);
    for (std::size_t i = 0; i < eyes.size(); ++i) {
        eyes[i].translation = glm::vec3(static_cast<float>(i), 1.6f, 0.0f);
    }
    const CameraPath path = make_walk(eyes, 10, 0);
    EXPECT_EQ(path.walk_offset, 0u);
    EXPECT_EQ(eye_at(path, 0).x, 0.0f) << "seed 0: frame 0 is the walk's start";
    EXPECT_EQ(eye_at(path, 5).x, 50.0f) << "frames spread over the whole walk";
    EXPECT_EQ(eye_at(path, 9).x, 90.0f);
    EXPECT_EQ(eye_at(path, 10).x, 0.0f) << "one walk per period";
    EXPECT_EQ(camera_transform(path, 3).translation, eyes[30].translation);
    const CameraPath seeded = make_walk(eyes, 10, 7);
    EXPECT_NE(eye_at(seeded, 0).x, 0.0f);
    EXPECT_EQ(seeded.walk_offset, make_walk(eyes, 10, 7).walk_offset) << "same seed, same path";
    EXPECT_NE(seeded.walk_offset, make_walk(eyes, 10, 8).walk_offset);
}

TEST(CaptureContactSheet, LabelsEveryStyle) {
    gpu::HostImage shot;
    shot.width = 160;
    shot.height = 90;
    shot.format = gpu::Format::RGBA8Unorm;
    shot.bytes.assign(160 * 90 * 4, 255);
    const gpu::HostImage sheet = contact_sheet({shot, shot, shot}, {"plain", "cel-rgb", "x"});
    EXPECT_GT(sheet.width, 3u * 160u);
    EXPECT_GT(sheet.height, 90u + static_cast<std::uint32_t>(tools::text_height()));
    std::size_t dark = 0;
    for (std::size_t i = 0; i < sheet.bytes.size(); i += 4) {
        dark += sheet.bytes[i] < 100 ? 1 : 0;
    }
    EXPECT_GT(dark, 30u) << "label text drawn";
}

TEST(ToolsText, DrawsInsideTheMeasuredBox) {
    gpu::HostImage img;
    img.width = 200;
    img.height = 40;
    img.format = gpu::Format::RGBA8Unorm;
    img.bytes.assign(200 * 40 * 4, 255);
    const int w = tools::text_width("Hello", 2);
    const int h = tools::text_height(2);
    EXPECT_EQ(w, 2 * tools::text_width("Hello", 1));
    EXPECT_GT(h, 10);
    tools::draw_text(img, 5, 3, "Hello", {0, 0, 0}, 2);
    int min_x = 200;
    int max_x = -1;
    int min_y = 40;
    int max_y = -1;
    for (int y = 0; y < 40; ++y) {
        for (int x = 0; x < 200; ++x) {
            if (img.bytes[(static_cast<std::size_t>(y) * 200 + x) * 4] < 128) {
                min_x = std::min(min_x, x);
                max_x = std::max(max_x, x);
                min_y = std::min(min_y, y);
                max_y = std::max(max_y, y);
            }
        }
    }
    ASSERT_GE(max_x, 0) << "something drawn";
    EXPECT_GE(min_x, 5);
    EXPECT_LT(max_x, 5 + w);
    EXPECT_GE(min_y, 3);
    EXPECT_LT(max_y, 3 + h);
    tools::draw_text(img, -50, -50, "clipped", {0, 0, 0}, 3); // must not write out of bounds
}

} // namespace
