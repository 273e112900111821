// hatch and combined through the tools, as users meet them: glTF node extras, level objects and
// presets choose the style, TAM and blend per object (through the one style parser), the
// inkwell-render flags reach the objects through the same parser, a malformed --tam folder is
// refused with one line and exit code 2, and the capture measures and reports both styles.
#include "capture_run.hpp"
#include "render_tool.hpp"
#include "report_data.hpp"
#include "report_folder.hpp"

#include <ink/styles/builtin.hpp>
#include <ink/tam/tam.hpp>
#include <ink/test/rgba_image.hpp>
#include <ink/test/tool_process.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

namespace {

using namespace ink;
using nlohmann::json;
namespace fs = std::filesystem;

void plugins(app::App& app) {
    app.add_plugin(styles::BuiltinStyles{});
}

// assets/scenes/style-mix.gltf with the extras of its cel-hsl and cel-bands spheres replaced.
// At 960 x 400 the plain sphere and the ground's left end lie in x < 400, the cel-hsl sphere in
// 470 .. 550 and the cel-bands one in 550 .. 640.
fs::path mix_scene(const json& hsl_node, const json& bands_node) {
    std::ifstream in(fs::path(INK_SOURCE_DIR) / "assets" / "scenes" / "style-mix.gltf");
    json gltf = json::parse(in);
    gltf["nodes"][2]["extras"]["inkwell"] = hsl_node;
    gltf["nodes"][3]["extras"]["inkwell"] = bands_node;
    const fs::path path = test::unique_temp("hatch-mix.gltf");
    std::ofstream(path) << gltf.dump(1);
    return path;
}

struct ToolRun {
    int code = 0;
    std::string err;
    test::RgbaImage image;
};

ToolRun render(render_tool::Options opt) {
    opt.width = 960;
    opt.height = 400;
    opt.validate = true;
    opt.out = test::unique_temp("hatch-tool.png").string();
    ::testing::internal::CaptureStderr();
    ToolRun r;
    r.code = render_tool::run(opt, plugins);
    r.err = ::testing::internal::GetCapturedStderr();
    if (r.code == 0) {
        r.image = test::load_rgba(opt.out);
    }
    fs::remove(opt.out);
    return r;
}

// The tool's own error lines on stderr (log lines start with a level letter).
std::vector<std::string> tool_lines(const std::string& err) {
    std::vector<std::string> out;
    std::istringstream lines(err);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind(render_tool::TOOL, 0) == 0) {
            out.push_back(line);
        }
    }
    return out;
}

std::size_t differing(const test::RgbaImage& a, const test::RgbaImage& b, int x0, int x1) {
    std::size_t n = 0;
    for (int y = 0; y < a.height; ++y) {
        for (int x = x0; x < x1; ++x) {
            n += std::memcmp(a.at(x, y), b.at(x, y), 3) != 0 ? 1 : 0;
        }
    }
    return n;
}

TEST(HatchTools, GltfNodeExtrasChooseHatchingPerObject) {
    render_tool::Options opt;
    opt.scene =
        mix_scene(
            {{"style", "combined"}, {"cel", "bands"}, {"tam", "stipple"}},
            {{"style", "hatch"}, {"tam", "crosshatch"}, {"hatch_scale", 4}, {"blend", "six-way"}})
            .string();
    const ToolRun own = render(opt);
    ASSERT_EQ(own.code, 0) << own.err;
    render_tool::Options as_plain = opt;
    as_plain.style = "plain";
    as_plain.style_given = true;
    const ToolRun plain = render(as_plain);
    ASSERT_EQ(plain.code, 0) << plain.err;
    EXPECT_EQ(differing(own.image, plain.image, 0, 400), 0u) << "the plain nodes stay plain";
    EXPECT_GT(differing(own.image, plain.image, 470, 550), 2000u) << "combined is not plain";
    EXPECT_GT(differing(own.image, plain.image, 550, 640), 2000u) << "hatch is not plain";
    // --hatch-blend reaches the objects through the style's parser: six-way becomes two-tone.
    render_tool::Options blend = opt;
    blend.hatch_blend = "two-tone";
    const ToolRun two_tone = render(blend);
    ASSERT_EQ(two_tone.code, 0) << two_tone.err;
    EXPECT_GT(differing(own.image, two_tone.image, 550, 640), 500u);
    EXPECT_EQ(differing(own.image, two_tone.image, 0, 400), 0u);
    // --tam, --hatch-scale and --hatch-coords too.
    render_tool::Options flags = opt;
    flags.tam = "splotch";
    flags.hatch_scale = 2.0;
    flags.hatch_scale_given = true;
    flags.hatch_coords = "screen";
    const ToolRun other = render(flags);
    ASSERT_EQ(other.code, 0) << other.err;
    EXPECT_GT(differing(own.image, other.image, 470, 550), 2000u);
    EXPECT_GT(differing(own.image, other.image, 550, 640), 2000u);
    fs::remove(opt.scene);
}

TEST(HatchTools, BadHatchingKeysNameTheFileAndPointer) {
    const std::pair<json, std::string> cases[] = {
        {{{"style", "hatch"}, {"blend", "four-way"}},
         "/nodes/3/extras/inkwell/blend: must be one of two-tone, table1, six-way, got "
         "\"four-way\""},
        {{{"style", "hatch"}, {"tam", "./missing-tam"}}, "/nodes/3/extras/inkwell/tam: "},
        {{{"style", "combined"}, {"cel", "hsv"}}, "/nodes/3/extras/inkwell/cel: must be one of"},
        {{{"style", "hatch"}, {"hatch_scale", -1}},
         "/nodes/3/extras/inkwell/hatch_scale: must be a number in (0, 1000], got -1"},
    };
    for (const auto& [extras, want] : cases) {
        render_tool::Options opt;
        opt.scene = mix_scene({{"style", "cel-hsl"}}, extras).string();
        const ToolRun r = render(opt);
        EXPECT_EQ(r.code, 2) << extras.dump();
        const std::vector<std::string> lines = tool_lines(r.err);
        ASSERT_EQ(lines.size(), 1u) << r.err;
        EXPECT_NE(lines[0].find(fs::path(opt.scene).filename().string() + ": " + want),
                  std::string::npos)
            << lines[0];
        fs::remove(opt.scene);
    }
}

TEST(HatchTools, TamFlagRefusesAMalformedFolderWithOneLine) {
    const fs::path dir = test::unique_temp("bad-tam");
    fs::copy(tam::default_tam_dir(tam::Style::Stipple), dir);
    fs::copy_file(dir / "tone0_128.png", dir / "tone4_128.png",
                  fs::copy_options::overwrite_existing);
    for (const char* style : {"plain", "hatch"}) {
        render_tool::Options opt;
        opt.mesh = "sphere";
        opt.style = style;
        opt.style_given = true;
        opt.tam = dir.string();
        const ToolRun r = render(opt);
        EXPECT_EQ(r.code, 2) << style << ": even when no object reads --tam";
        const std::vector<std::string> lines = tool_lines(r.err);
        ASSERT_EQ(lines.size(), 1u) << r.err;
        EXPECT_NE(lines[0].find("tam.json: /images/16/measured: records"), std::string::npos)
            << lines[0];
    }
    render_tool::Options opt;
    opt.mesh = "sphere";
    opt.tam = "charcoal";
    const ToolRun name = render(opt);
    EXPECT_EQ(name.code, 2);
    EXPECT_NE(name.err.find("\"charcoal\" is neither a TAM name"), std::string::npos) << name.err;
    fs::remove_all(dir);
}

TEST(HatchTools, LevelObjectsAndPresetsPickTheirTams) {
    const json level = {{"inkwell_level", 1},
                        {"objects",
                         {{{"mesh", "sphere"},
                           {"position", {-1.2, 0, 0}},
                           {"color", {1, 1, 1}},
                           {"style", "hatch"},
                           {"tam", "stipple"},
                           {"coords", "object"}},
                          {{"mesh", "sphere"},
                           {"position", {1.2, 0, 0}},
                           {"color", {0.9, 0.5, 0.3}},
                           {"preset", "combined-paper"}}}}};
    render_tool::Options opt;
    opt.scene = test::unique_temp("hatch-level.json").string();
    std::ofstream(opt.scene) << level.dump(1);
    const ToolRun own = render(opt);
    ASSERT_EQ(own.code, 0) << own.err;
    render_tool::Options other = opt;
    other.tam = "hatch";
    const ToolRun hatch = render(other);
    ASSERT_EQ(hatch.code, 0) << hatch.err;
    EXPECT_GT(differing(own.image, hatch.image, 0, 480), 2000u) << "the stipple TAM was used";
    fs::remove(opt.scene);
}

TEST(HatchTools, TheCaptureMeasuresAndReportsHatchAndCombined) {
    capture::Options opt;
    opt.frames = 3;
    opt.warmup = 1;
    opt.rounds = 1;
    opt.width = 160;
    opt.height = 90;
    opt.validate = true;
    const std::vector<std::string> measured = {"plain", "hatch", "combined"};
    capture::Progress progress("test", false);
    std::atomic<bool> stop{false};
    auto result = capture::run_capture(opt, measured, progress, stop, plugins);
    ASSERT_TRUE(result) << result.error().message;
    EXPECT_EQ(result->pipelines_during, 0u) << "nothing compiled in measured frames";
    const fs::path dir = test::unique_temp("hatch-report");
    auto folder = capture::ReportFolder::open(dir);
    ASSERT_TRUE(folder) << folder.error().message;
    ASSERT_TRUE(capture::write_report(*folder, *result));
    std::ifstream in(dir / "report.json");
    const json report = json::parse(in);
    std::set<std::string> styles;
    for (const json& s : report["styles"]) {
        styles.insert(s.is_string() ? s.get<std::string>() : s.value("name", ""));
    }
    for (const char* name : {"hatch", "combined"}) {
        EXPECT_TRUE(styles.count(name)) << report["styles"].dump();
        EXPECT_TRUE(fs::exists(dir / capture::screenshot_name(name))) << name;
    }
    fs::remove_all(dir);
}

TEST(HatchTools, CaptureStylesAllIncludesHatchAndCombined) {
    // The binary as users run it: "--styles all" is every registered style, hatching included.
    const fs::path dir = test::unique_temp("hatch-capture-all");
    const test::ToolResult r =
        test::run_tool(test::tool_path("inkwell-capture"),
                       "--styles all --frames 1 --warmup 0 --rounds 1 --width 64 --height 36 "
                       "--validate --out " +
                           dir.string());
    ASSERT_EQ(r.code, 0) << r.err;
    std::ifstream in(dir / "report.json");
    const json report = json::parse(in);
    std::vector<std::string> names;
    for (const json& s : report["styles"]) {
        names.push_back(s.value("name", ""));
    }
    const std::vector<std::string> expected = {"plain",     "cel-rgb", "cel-hsl",
                                               "cel-bands", "hatch",   "combined"};
    EXPECT_EQ(names, expected) << report["styles"].dump();
    for (const char* name : {"hatch", "combined"}) {
        EXPECT_TRUE(fs::exists(dir / capture::screenshot_name(name))) << name;
    }
    fs::remove_all(dir);
}

} // namespace
