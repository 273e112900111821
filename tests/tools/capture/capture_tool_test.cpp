// End-to-end tests of inkwell-capture on lavapipe: the binary as a user runs it, the files as a
// user reads them. One small capture (3 styles, 2 rounds, 5 frames, 160x90) is shared by the
// checks; a second one with the same seed checks the screenshots are reproducible.
#include "capture_test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <map>
#include <regex>

namespace {

using namespace ink::capture_test;
using nlohmann::json;

constexpr int ROUNDS = 2;
constexpr int FRAMES = 5;

// One CSV row of report.csv.
struct Row {
    std::string style;
    int round = 0;
    int frame = 0;
    double cpu_ms = 0.0;
    std::vector<std::string> gpu; // per gpu_*_ms column, "" when unavailable
    int draws = 0;
    int binds = 0;
};

struct Csv {
    std::vector<std::string> header;
    std::vector<Row> rows;
};

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ',')) {
        cells.push_back(cell);
    }
    if (!line.empty() && line.back() == ',') {
        cells.emplace_back();
    }
    return cells;
}

Csv parse_csv(const std::string& text) {
    Csv csv;
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    csv.header = split(line);
    const std::size_t gpu_cols = csv.header.size() - 6;
    while (std::getline(in, line)) {
        const auto c = split(line);
        EXPECT_EQ(c.size(), csv.header.size()) << line;
        if (c.size() != csv.header.size()) {
            continue;
        }
        Row r;
        r.style = c[0];
        r.round = std::stoi(c[1]);
        r.frame = std::stoi(c[2]);
        r.cpu_ms = std::stod(c[3]);
        r.gpu.assign(c.begin() + 4, c.begin() + 4 + static_cast<std::ptrdiff_t>(gpu_cols));
        r.draws = std::stoi(c[4 + gpu_cols]);
        r.binds = std::stoi(c[5 + gpu_cols]);
        csv.rows.push_back(r);
    }
    return csv;
}

// Nearest-rank percentile, as docs/timing.md defines it.
double nearest_rank(std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    const auto rank =
        static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(v.size())));
    return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
}

class CaptureTool : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        s_styles = three_styles();
        s_dir = fresh_dir("main") / "report";
        s_code = run_tool(args(s_dir, 7), &s_out, &s_err);
    }
    static void TearDownTestSuite() { fs::remove_all(s_dir.parent_path()); }

    static std::string args(const std::filesystem::path& dir, int seed) {
        return "--styles " + comma_list(s_styles) + " --rounds " + std::to_string(ROUNDS) +
               " --frames " + std::to_string(FRAMES) +
               " --warmup 2 --width 160 --height 90 --validate --seed " + std::to_string(seed) +
               " --out " + dir.string();
    }

    void SetUp() override {
        if (s_code != 0 && no_device(s_err)) {
            GTEST_SKIP() << "no Vulkan device: " << s_err;
        }
        ASSERT_EQ(s_code, 0) << s_err;
    }

    static json report() { return json::parse(read_bytes(s_dir / "report.json")); }

    static inline std::vector<std::string> s_styles;
    static inline std::filesystem::path s_dir;
    static inline int s_code = -1;
    static inline std::string s_out;
    static inline std::string s_err;
};

TEST_F(CaptureTool, WritesEveryFileAndPrintsTheHtmlPath) {
    for (const char* name : {"report.json", "report.csv", "report.html", "contact-sheet.png"}) {
        EXPECT_TRUE(fs::is_regular_file(s_dir / name)) << name;
        EXPECT_GT(fs::file_size(s_dir / name), 0u) << name;
    }
    for (const std::string& style : s_styles) {
        EXPECT_TRUE(fs::is_regular_file(s_dir / ("screenshot-" + style + ".png"))) << style;
    }
    for (const std::string& name : list_dir(s_dir)) {
        EXPECT_NE(name.rfind(".inkwell-capture-", 0), 0u) << "temporary folder left: " << name;
    }
    EXPECT_EQ(s_out, (s_dir / "report.html").string() + "\n");
    EXPECT_EQ(s_err.find("\r"), std::string::npos) << "no progress bar when not a terminal";
    EXPECT_NE(s_err.find("round 2/2"), std::string::npos) << "plain progress lines: " << s_err;
}

TEST_F(CaptureTool, JsonDescribesTheRun) {
    const json r = report();
    EXPECT_EQ(r["inkwell_capture"], 1);
    EXPECT_FALSE(r["device"]["name"].get<std::string>().empty());
    EXPECT_FALSE(r["device"]["driver"].get<std::string>().empty());
    EXPECT_TRUE(
        std::regex_match(r["device"]["vulkan"].get<std::string>(), std::regex(R"(\d+\.\d+\.\d+)")));
    EXPECT_EQ(r["resolution"]["width"], 160);
    EXPECT_EQ(r["resolution"]["height"], 90);
    EXPECT_GT(r["scene"]["triangles"].get<std::uint64_t>(), 0u);
    EXPECT_TRUE(r["malloc_tuning"].is_boolean());
    EXPECT_TRUE(std::regex_match(r["date"].get<std::string>(),
                                 std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)")));
    EXPECT_NE(r["command_line"].get<std::string>().find("--styles " + comma_list(s_styles)),
              std::string::npos);
    EXPECT_EQ(r["pipelines"]["created_during_measurement"], 0)
        << "prepare() prewarmed every style: switching compiles nothing";
    EXPECT_EQ(r["settings"]["seed"], 7);
    ASSERT_EQ(r["styles"].size(), s_styles.size());
    for (std::size_t i = 0; i < s_styles.size(); ++i) {
        const json& s = r["styles"][i];
        EXPECT_EQ(s["name"], s_styles[i]);
        EXPECT_EQ(s["frames"], ROUNDS * FRAMES);
        for (const char* k : {"min", "mean", "median", "p95", "p99", "max"}) {
            EXPECT_GT(s["cpu_ms"][k].get<double>(), 0.0) << k;
        }
        EXPECT_LE(s["cpu_ms"]["min"].get<double>(), s["cpu_ms"]["median"].get<double>());
        EXPECT_LE(s["cpu_ms"]["median"].get<double>(), s["cpu_ms"]["p95"].get<double>());
        EXPECT_LE(s["cpu_ms"]["p99"].get<double>(), s["cpu_ms"]["max"].get<double>());
        // FPS = frames / elapsed, the timing module's definition.
        EXPECT_NEAR(s["fps"].get<double>(),
                    ROUNDS * FRAMES / (s["cpu_ms"]["elapsed_ms"].get<double>() / 1000.0), 1e-6);
        EXPECT_GT(s["draws"]["min"].get<int>(), 0);
        EXPECT_GE(s["pipeline_binds"]["min"].get<int>(), 1);
        EXPECT_TRUE(s["gpu_ms"].contains("scene"));
    }
}

TEST_F(CaptureTool, JsonMatchesTheCsv) {
    const json r = report();
    const Csv csv = parse_csv(read_bytes(s_dir / "report.csv"));
    ASSERT_GE(csv.header.size(), 6u);
    EXPECT_EQ(csv.header[0], "style");
    EXPECT_EQ(csv.header[3], "cpu_ms");
    EXPECT_EQ(csv.header[4], "gpu_scene_ms");
    EXPECT_EQ(csv.header[csv.header.size() - 2], "draws");
    EXPECT_EQ(csv.header.back(), "pipeline_binds");
    ASSERT_EQ(csv.rows.size(), s_styles.size() * ROUNDS * FRAMES);
    for (const json& s : r["styles"]) {
        const std::string name = s["name"];
        std::vector<double> all;
        std::map<int, std::vector<double>> by_round;
        std::size_t gpu_rows = 0;
        for (const Row& row : csv.rows) {
            if (row.style == name) {
                all.push_back(row.cpu_ms);
                by_round[row.round].push_back(row.cpu_ms);
                gpu_rows += row.gpu[0].empty() ? 0 : 1;
                EXPECT_GE(row.frame, 0);
                EXPECT_LT(row.frame, FRAMES);
            }
        }
        ASSERT_EQ(all.size(), s["frames"].get<std::size_t>()) << name;
        EXPECT_NEAR(nearest_rank(all, 50), s["cpu_ms"]["median"].get<double>(), 1e-9) << name;
        EXPECT_NEAR(nearest_rank(all, 95), s["cpu_ms"]["p95"].get<double>(), 1e-9) << name;
        EXPECT_NEAR(nearest_rank(all, 0), s["cpu_ms"]["min"].get<double>(), 1e-9) << name;
        EXPECT_NEAR(nearest_rank(all, 100), s["cpu_ms"]["max"].get<double>(), 1e-9) << name;
        EXPECT_EQ(gpu_rows, s["gpu_frames"].get<std::size_t>()) << name;
        ASSERT_EQ(by_round.size(), static_cast<std::size_t>(ROUNDS));
        for (const json& round : s["rounds"]) {
            EXPECT_NEAR(nearest_rank(by_round[round["round"].get<int>()], 50),
                        round["median_ms"].get<double>(), 1e-9);
        }
    }
}

TEST_F(CaptureTool, GpuTimesOfEveryMeasuredFrameArrive) {
    // The drain frames after each segment collect the last frames' GPU times.
    for (const json& s : report()["styles"]) {
        if (!report()["device"]["timestamps"].get<bool>()) {
            GTEST_SKIP() << "the device has no timestamp queries";
        }
        EXPECT_EQ(s["gpu_frames"], ROUNDS * FRAMES) << s["name"];
        EXPECT_GT(s["gpu_ms"]["scene"]["median"].get<double>(), 0.0);
    }
}

TEST_F(CaptureTool, RatioOfPlainToItselfIsOne) {
    const json r = report();
    ASSERT_EQ(r["baseline"], "plain");
    const json& plain = r["styles"][0];
    ASSERT_EQ(plain["name"], "plain");
    EXPECT_EQ(plain["ratio_to_plain"]["median"].get<double>(), 1.0);
    EXPECT_EQ(plain["ratio_to_plain"]["min"].get<double>(), 1.0);
    EXPECT_EQ(plain["ratio_to_plain"]["max"].get<double>(), 1.0);
    for (const json& s : r["styles"]) {
        // Each round's ratio is that round's median over plain's median in the same round.
        std::vector<double> ratios;
        for (std::size_t i = 0; i < s["rounds"].size(); ++i) {
            const double expected = s["rounds"][i]["median_ms"].get<double>() /
                                    plain["rounds"][i]["median_ms"].get<double>();
            EXPECT_NEAR(s["rounds"][i]["ratio_to_plain"].get<double>(), expected, 1e-12);
            ratios.push_back(expected);
        }
        EXPECT_NEAR(s["ratio_to_plain"]["median"].get<double>(), nearest_rank(ratios, 50), 1e-12);
        EXPECT_NEAR(s["ratio_to_plain"]["min"].get<double>(), nearest_rank(ratios, 0), 1e-12);
        EXPECT_NEAR(s["ratio_to_plain"]["max"].get<double>(), nearest_rank(ratios, 100), 1e-12);
    }
}

TEST_F(CaptureTool, ScreenshotsOfDifferentStylesDiffer) {
    std::vector<Image> shots;
    for (const std::string& style : s_styles) {
        shots.push_back(load_png(s_dir / ("screenshot-" + style + ".png")));
        ASSERT_EQ(shots.back().width, 160) << style;
        ASSERT_EQ(shots.back().height, 90) << style;
    }
    for (std::size_t a = 0; a < shots.size(); ++a) {
        for (std::size_t b = a + 1; b < shots.size(); ++b) {
            EXPECT_NE(shots[a].rgba, shots[b].rgba) << s_styles[a] << " vs " << s_styles[b];
        }
    }
    const Image sheet = load_png(s_dir / "contact-sheet.png");
    EXPECT_GT(sheet.width, static_cast<int>(160 * s_styles.size())) << "side by side";
    EXPECT_GT(sheet.height, 90) << "room for the labels";
}

TEST_F(CaptureTool, SameSeedGivesIdenticalScreenshots) {
    const fs::path again = fresh_dir("again");
    std::string err;
    ASSERT_EQ(run_tool(args(again, 7), nullptr, &err), 0) << err;
    for (const std::string& style : s_styles) {
        const std::string name = "screenshot-" + style + ".png";
        EXPECT_EQ(read_bytes(s_dir / name), read_bytes(again / name)) << name;
    }
    // Another seed starts the orbit elsewhere: frame 0 shows another view.
    const fs::path other = fresh_dir("other-seed");
    ASSERT_EQ(run_tool("--styles plain --rounds 1 --frames 1 --warmup 0 --width 160 --height 90 "
                       "--seed 8 --out " +
                           other.string(),
                       nullptr, &err),
              0)
        << err;
    EXPECT_NE(load_png(s_dir / "screenshot-plain.png").rgba,
              load_png(other / "screenshot-plain.png").rgba);
    fs::remove_all(again);
    fs::remove_all(other);
}

TEST_F(CaptureTool, HtmlIsSelfContained) {
    const std::string html = read_bytes(s_dir / "report.html");
    auto count = [&](const std::string& needle) {
        std::size_t n = 0;
        for (std::size_t at = html.find(needle); at != std::string::npos;
             at = html.find(needle, at + 1)) {
            ++n;
        }
        return n;
    };
    EXPECT_EQ(count("<svg"), s_styles.size() + 1) << "a frame-time chart per style + ratios";
    EXPECT_EQ(count("src=\"data:image/png;base64,"), s_styles.size());
    EXPECT_EQ(count("<script"), 0u);
    EXPECT_EQ(count("<link"), 0u);
    EXPECT_EQ(count("src=\"http"), 0u);
    EXPECT_EQ(count("url("), 0u);
    for (const std::string& style : s_styles) {
        EXPECT_GT(count(style), 2u) << style;
    }
}

TEST_F(CaptureTool, RewritingAReportReplacesItWhole) {
    // A second run into the same folder leaves one consistent report, no temporaries.
    const fs::path dir = fresh_dir("rewrite");
    std::string err;
    ASSERT_EQ(run_tool("--styles plain --rounds 1 --frames 2 --warmup 0 --width 64 --height 36 "
                       "--out " +
                           dir.string(),
                       nullptr, &err),
              0)
        << err;
    ASSERT_EQ(run_tool("--styles plain --rounds 1 --frames 3 --warmup 0 --width 64 --height 36 "
                       "--out " +
                           dir.string(),
                       nullptr, &err),
              0)
        << err;
    const json r = json::parse(read_bytes(dir / "report.json"));
    EXPECT_EQ(r["styles"][0]["frames"], 3);
    EXPECT_EQ(parse_csv(read_bytes(dir / "report.csv")).rows.size(), 3u);
    EXPECT_EQ(list_dir(dir).size(), 5u) << "json, csv, html, contact sheet, one screenshot";
    fs::remove_all(dir);
}

TEST(CaptureToolWalk, TheDefaultSceneIsWalkedThroughAndOtherScenesOrbit) {
    // The default scene is the sample game's courtyard, walked by courtyard.walk.
    const fs::path walk = fresh_dir("walk");
    std::string err;
    const int code = run_tool("--styles plain --rounds 1 --frames 3 --warmup 0 --width 64 "
                              "--height 36 --out " +
                                  walk.string(),
                              nullptr, &err);
    if (code != 0 && no_device(err)) {
        GTEST_SKIP() << err;
    }
    ASSERT_EQ(code, 0) << err;
    const json r = json::parse(read_bytes(walk / "report.json"));
    EXPECT_NE(r["scene"]["file"].get<std::string>().find("courtyard.gltf"), std::string::npos);
    EXPECT_EQ(r["camera"]["path"], "walk");
    EXPECT_GT(r["camera"]["walk_seconds"].get<double>(), 20.0) << "a walk through the level";
    EXPECT_NE(r["camera"]["walk_file"].get<std::string>().find("courtyard.walk"),
              std::string::npos);
    // --walk orbit orbits the same level instead.
    const fs::path orbit = fresh_dir("orbit");
    ASSERT_EQ(run_tool("--styles plain --rounds 1 --frames 3 --warmup 0 --width 64 --height 36 "
                       "--walk orbit --out " +
                           orbit.string(),
                       nullptr, &err),
              0)
        << err;
    EXPECT_EQ(json::parse(read_bytes(orbit / "report.json"))["camera"]["path"], "orbit");
    EXPECT_NE(load_png(walk / "screenshot-plain.png").rgba,
              load_png(orbit / "screenshot-plain.png").rgba);
    fs::remove_all(walk);
    fs::remove_all(orbit);
}

// Error paths: one line on stderr, exit 2, and no report files.
class CaptureToolErrors : public ::testing::Test {
  protected:
    void TearDown() override {
        for (const fs::path& p : m_made) {
            fs::remove_all(p);
        }
    }
    // A fresh folder removed again after the test.
    fs::path scratch(const std::string& name) {
        m_made.push_back(fresh_dir(name));
        return m_made.back();
    }
    void expect_error(const std::string& args, const std::string& mention, const fs::path& dir) {
        std::string out;
        std::string err;
        EXPECT_EQ(run_tool(args, &out, &err), 2) << err;
        EXPECT_EQ(line_count(err), 1u) << err;
        EXPECT_NE(err.find(mention), std::string::npos) << err;
        EXPECT_TRUE(out.empty()) << out;
        if (fs::is_directory(dir)) {
            EXPECT_TRUE(list_dir(dir).empty()) << "files left in " << dir;
        }
    }
    std::vector<fs::path> m_made;
};

TEST_F(CaptureToolErrors, UnknownStyle) {
    const fs::path dir = scratch("err-style") / "out";
    expect_error("--styles plain,no-such-style --frames 1 --out " + dir.string(), "no-such-style",
                 dir);
    EXPECT_FALSE(fs::exists(dir)) << "checked before anything is created";
}

TEST_F(CaptureToolErrors, UnknownStyleListsTheRegisteredOnes) {
    const fs::path dir = scratch("err-toon") / "out";
    expect_error("--styles plain,toon --frames 1 --out " + dir.string(),
                 "unknown style 'toon' (all|level|plain|cel-rgb|cel-hsl|cel-bands", dir);
    EXPECT_FALSE(fs::exists(dir));
}

TEST_F(CaptureToolErrors, MissingScene) {
    const fs::path dir = scratch("err-scene") / "out";
    expect_error("--scene /nonexistent/level.json --frames 1 --out " + dir.string(),
                 "/nonexistent/level.json", dir);
}

TEST_F(CaptureToolErrors, UnparsableScene) {
    const fs::path base = scratch("err-bad-scene");
    const fs::path level = base / "broken.json";
    std::ofstream(level) << "{ \"inkwell_level\": 1, \"objects\": [ { \"mesh\": \"teapot\" } ] }";
    const fs::path dir = base / "out";
    std::string err;
    const int code =
        run_tool("--scene " + level.string() + " --styles plain --frames 1 --out " + dir.string(),
                 nullptr, &err);
    if (no_device(err)) {
        GTEST_SKIP() << err;
    }
    EXPECT_EQ(code, 2) << err;
    EXPECT_EQ(line_count(err), 1u) << err;
    EXPECT_NE(err.find("teapot"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir / "report.json"));
    EXPECT_TRUE(!fs::exists(dir) || list_dir(dir).empty());
}

TEST_F(CaptureToolErrors, BadWalks) {
    const fs::path base = scratch("err-walk");
    const fs::path demo = fs::path(INK_SOURCE_DIR) / "assets/levels/demo.json";
    std::string err;
    int code = run_tool("--scene " + demo.string() + " --walk " + (base / "w.walk").string() +
                            " --styles plain --frames 1 --out " + (base / "a").string(),
                        nullptr, &err);
    if (no_device(err)) {
        GTEST_SKIP() << err;
    }
    EXPECT_EQ(code, 2) << err;
    EXPECT_EQ(line_count(err), 1u) << err;
    EXPECT_NE(err.find("walks need a glTF level"), std::string::npos) << err;
    const fs::path bad = base / "bad.walk";
    std::ofstream(bad) << "0 press W\n1 dance\n";
    code = run_tool("--walk " + bad.string() + " --styles plain --frames 1 --out " +
                        (base / "b").string(),
                    nullptr, &err);
    EXPECT_EQ(code, 2) << err;
    EXPECT_EQ(line_count(err), 1u) << err;
    EXPECT_NE(err.find("bad.walk:2: unknown action 'dance'"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(base / "b" / "report.json"));
}

// Issue 18: --camera scene keeps the scene's own camera still: every measured frame and round
// shows the same view, the report says so, and it takes no walk.
TEST_F(CaptureToolErrors, TheScenesOwnCameraStaysStill) {
    const fs::path base = scratch("scene-camera");
    const fs::path demo = fs::path(INK_SOURCE_DIR) / "assets/levels/demo.json";
    std::string err;
    const int code = run_tool("--scene " + demo.string() +
                                  " --camera scene --styles plain --rounds 1 --frames 4 "
                                  "--warmup 0 --width 96 --height 54 --out " +
                                  (base / "still").string(),
                              nullptr, &err);
    if (no_device(err)) {
        GTEST_SKIP() << err;
    }
    ASSERT_EQ(code, 0) << err;
    const json r = json::parse(read_bytes(base / "still" / "report.json"));
    EXPECT_EQ(r["camera"]["path"], "scene");
    ASSERT_EQ(run_tool("--scene " + demo.string() +
                           " --seed 7 --camera scene --styles plain --rounds 1 --frames 4 "
                           "--warmup 0 --width 96 --height 54 --out " +
                           (base / "seed").string(),
                       nullptr, &err),
              0)
        << err;
    EXPECT_EQ(load_png(base / "still" / "screenshot-plain.png").rgba,
              load_png(base / "seed" / "screenshot-plain.png").rgba)
        << "the seed moves the capture's own camera, not the scene's";
    // The orbit moves away from the authored view.
    ASSERT_EQ(run_tool("--scene " + demo.string() +
                           " --seed 7 --styles plain --rounds 1 --frames 4 --warmup 0 --width 96 "
                           "--height 54 --out " +
                           (base / "orbit").string(),
                       nullptr, &err),
              0)
        << err;
    EXPECT_NE(load_png(base / "still" / "screenshot-plain.png").rgba,
              load_png(base / "orbit" / "screenshot-plain.png").rgba);
    expect_error("--camera scene --walk " + (base / "w.walk").string() +
                     " --styles plain --frames 1 --out " + (base / "x").string(),
                 "takes no --walk", base / "x");
    expect_error("--camera sky --frames 1 --out " + (base / "y").string(), "--camera", base / "y");
}

TEST_F(CaptureToolErrors, UnwritableOut) {
    const fs::path base = scratch("err-out");
    const fs::path file = base / "a-file";
    std::ofstream(file) << "not a folder";
    expect_error("--styles plain --frames 1 --out " + file.string(), file.string(), base / "none");
    expect_error("--styles plain --frames 1 --out " + (file / "below").string(), "below",
                 base / "none");
    EXPECT_EQ(list_dir(base), std::vector<std::string>{"a-file"});
}

TEST_F(CaptureToolErrors, NoSuchDevice) {
    const fs::path dir = scratch("err-device") / "out";
    expect_error("--styles plain --frames 1 --device no-such-gpu-xyz --out " + dir.string(),
                 "no-such-gpu-xyz", dir);
    EXPECT_FALSE(fs::exists(dir)) << "an empty folder the tool created is removed again";
}

TEST_F(CaptureToolErrors, BadArguments) {
    std::string err;
    EXPECT_EQ(run_tool("--frames 0 --out /tmp/x", nullptr, &err), 2);
    EXPECT_EQ(line_count(err), 1u) << err;
    EXPECT_EQ(run_tool("--styles plain", nullptr, &err), 2) << "--out is required";
    EXPECT_EQ(line_count(err), 1u) << err;
    EXPECT_EQ(run_tool("--no-such-flag --out /tmp/x", nullptr, &err), 2);
    EXPECT_EQ(run_tool("--styles plain,plain --out /tmp/x", nullptr, &err), 2);
    EXPECT_NE(err.find("twice"), std::string::npos) << err;
}

TEST_F(CaptureToolErrors, BadOutlines) {
    const fs::path dir = scratch("err-outline") / "out";
    expect_error("--outline glow --frames 1 --out " + dir.string(), "unknown outline 'glow'", dir);
    expect_error("--outline none,hull,hull --frames 1 --out " + dir.string(), "twice", dir);
    expect_error("--outline hull --outline-color 12345 --frames 1 --out " + dir.string(),
                 "--outline-color 12345", dir);
    EXPECT_FALSE(fs::exists(dir));
    std::string err;
    EXPECT_EQ(run_tool("--edges sobel --out " + dir.string(), nullptr, &err), 2);
    EXPECT_EQ(line_count(err), 1u) << err;
}

class CaptureToolOutlines : public CaptureToolErrors {};

// Each style under each outline, in one run: the outline passes are timed and every outlined
// segment has its ratio to the same style without outline.
TEST_F(CaptureToolOutlines, AreMeasuredAgainstTheSameStyleWithout) {
    const fs::path dir = scratch("outlines") / "out";
    std::string err;
    const int code = run_tool("--styles plain,cel-hsl --outline none,hull,both --rounds 1 "
                              "--frames 3 --warmup 1 --width 160 --height 90 --validate --out " +
                                  dir.string(),
                              nullptr, &err);
    if (no_device(err)) {
        GTEST_SKIP() << err;
    }
    ASSERT_EQ(code, 0) << err;
    const json r = json::parse(read_bytes(dir / "report.json"));
    EXPECT_EQ(r["settings"]["styles"], (json{"plain", "plain+hull", "plain+both", "cel-hsl",
                                             "cel-hsl+hull", "cel-hsl+both"}));
    const auto passes = r["gpu_passes"].get<std::vector<std::string>>();
    if (r["device"]["timestamps"].get<bool>()) {
        EXPECT_NE(std::find(passes.begin(), passes.end(), "hull"), passes.end());
        EXPECT_NE(std::find(passes.begin(), passes.end(), "edges"), passes.end());
    }
    for (const json& s : r["styles"]) {
        const std::string name = s["name"];
        EXPECT_EQ(s["ratio_to_no_outline"].is_null(), name.find('+') == std::string::npos) << name;
        EXPECT_TRUE(fs::is_regular_file(dir / s["screenshot"].get<std::string>())) << name;
    }
    EXPECT_NE(read_bytes(dir / "screenshot-plain.png"),
              read_bytes(dir / "screenshot-plain_hull.png"))
        << "the outline shows";
    EXPECT_EQ(r["pipelines"]["created_during_measurement"], 0);
}

// Issue 18: the `level` segment draws the scene as authored (the courtyard's own styles and
// outlines), beside a style forced on every object, with no pipeline compiled while measured.
TEST_F(CaptureToolOutlines, TheLevelSegmentKeepsTheScenesOwnStylesAndOutlines) {
    const fs::path dir = scratch("level") / "out";
    std::string err;
    const int code = run_tool("--styles level,plain --outline none,hull --rounds 1 --frames 3 "
                              "--warmup 1 --width 160 --height 90 --validate --out " +
                                  dir.string(),
                              nullptr, &err);
    if (no_device(err)) {
        GTEST_SKIP() << err;
    }
    ASSERT_EQ(code, 0) << err;
    const json r = json::parse(read_bytes(dir / "report.json"));
    EXPECT_EQ(r["settings"]["styles"], (json{"level", "plain", "plain+hull"}))
        << "--outline does not apply to the level segment";
    EXPECT_NE(read_bytes(dir / "screenshot-level.png"), read_bytes(dir / "screenshot-plain.png"))
        << "the courtyard's hatch and cel objects are not drawn plain";
    EXPECT_NE(read_bytes(dir / "screenshot-level.png"),
              read_bytes(dir / "screenshot-plain_hull.png"));
    EXPECT_EQ(r["pipelines"]["created_during_measurement"], 0);
}

// Issue 13: numeric flags refuse NaN and infinities (--seed once said "Could not convert") and
// print ranges people can read.
TEST_F(CaptureToolErrors, NumericFlagsRefuseNanAndInfinityWithReadableRanges) {
    const fs::path dir = scratch("numeric");
    for (const char* flag : {"--frames nan", "--frames inf", "--warmup -inf", "--rounds 1e400",
                             "--seed nan", "--seed -5", "--width nan", "--height inf"}) {
        std::string err;
        EXPECT_EQ(
            run_tool(std::string(flag) + " --styles plain --out " + dir.string(), nullptr, &err), 2)
            << flag;
        EXPECT_EQ(line_count(err), 1u) << err;
        EXPECT_LT(err.size(), 160u) << "a range people can read: " << err;
        EXPECT_NE(err.find("must be a"), std::string::npos) << flag << ": " << err;
    }
}

// Issue 13: a device lost at frame K ends a long capture within 2 s of the loss (against a run
// of the same setup that stops by itself), with one line, exit code 3 and no report.
TEST_F(CaptureToolErrors, DeviceLostEndsTheRunPromptly) {
    const fs::path dir = scratch("lost");
    const std::string common = "--styles plain --warmup 0 --rounds 1 --width 64 --height 36 ";
    std::string err;
    const auto timed = [&](const std::string& args, const std::string& env) {
        const auto start = std::chrono::steady_clock::now();
        const int code = run_tool(args, nullptr, &err, env);
        return std::make_pair(
            code, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    };
    const auto [base_code, base_seconds] =
        timed(common + "--frames 5 --out " + (dir / "base").string(), "");
    ASSERT_EQ(base_code, 0) << err;
    const auto [code, seconds] = timed(common + "--frames 1000000 --out " + (dir / "lost").string(),
                                       "INK_INJECT_DEVICE_LOST=5");
    EXPECT_EQ(code, 3) << err;
    EXPECT_EQ(line_count(err), 1u) << err;
    EXPECT_NE(err.find("inkwell-capture: the GPU device was lost"), std::string::npos) << err;
    EXPECT_LT(seconds, base_seconds + 2.0) << "the run did not end promptly after the loss";
    EXPECT_FALSE(fs::exists(dir / "lost" / "report.json"));
}

TEST(CaptureToolHelp, DocumentsEveryFlag) {
    std::string out;
    ASSERT_EQ(run_tool("--help", &out), 0);
    for (const char* flag : {"--scene", "--walk", "--styles", "--frames", "--warmup", "--rounds",
                             "--width", "--height", "--device", "--seed", "--validate", "--out",
                             "--outline", "--outline-width", "--outline-color", "--edges"}) {
        EXPECT_NE(out.find(flag), std::string::npos) << flag;
    }
    EXPECT_NE(out.find("plain"), std::string::npos) << "lists the registered styles";
}

} // namespace
