// test-stripes end to end: registered by a plugin under tests/, it renders a level through
// inkwell-render's own code (render_tool::run), its key bits reach specialize(), its parameters
// go through the one parser (bad values name the file and JSON pointer), and the capture
// measures and reports it by name.
#include "capture_run.hpp"
#include "render_tool.hpp"
#include "report_data.hpp"
#include "report_folder.hpp"
#include "stripes_style.hpp"

#include <ink/styles/builtin.hpp>
#include <ink/test/rgba_image.hpp>
#include <ink/test/tool_process.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <set>

namespace {

using namespace ink;
using nlohmann::json;

void plugins(app::App& app) {
    app.add_plugin(styles::BuiltinStyles{});
    app.add_plugin(test::StripesPlugin{});
}

// A level of two spheres in test-stripes (6 red bands, 3 blue bands) and a plain cube.
std::filesystem::path write_level(const json& left_stripes = 6) {
    const json level = {{"inkwell_level", 1},
                        {"objects",
                         {{{"mesh", "sphere"},
                           {"detail", 2},
                           {"position", {-1.3, 0, 0}},
                           {"style", "test-stripes"},
                           {"stripes", left_stripes},
                           {"stripe_color", {1, 0, 0}}},
                          {{"mesh", "sphere"},
                           {"detail", 2},
                           {"position", {1.3, 0, 0}},
                           {"style", "test-stripes"},
                           {"stripes", 3},
                           {"stripe_color", {0, 0, 1}}},
                          {{"mesh", "cube"}, {"position", {0, -1.6, 0}}, {"scale", 0.4}}}}};
    const std::filesystem::path path = test::unique_temp("stripes.json");
    std::ofstream(path) << level.dump(2);
    return path;
}

// Bands down the centre column of the sphere drawn in `channel` (red 0, blue 2): runs of full
// colour (> 200) and half colour (90..160) in the column with most such pixels.
int bands(const test::RgbaImage& img, int channel) {
    int best_x = -1;
    int best = 0;
    for (int x = 0; x < img.width; ++x) {
        int n = 0;
        for (int y = 0; y < img.height; ++y) {
            const std::uint8_t* p = img.at(x, y);
            const int other = (p[0] + p[1] + p[2]) - p[channel];
            n += p[channel] > 90 && other < 40 ? 1 : 0;
        }
        if (n > best) {
            best = n;
            best_x = x;
        }
    }
    int runs = 0;
    int last = -1;
    for (int y = 0; best_x >= 0 && y < img.height; ++y) {
        const std::uint8_t* p = img.at(best_x, y);
        const int v = p[channel];
        const int other = (p[0] + p[1] + p[2]) - v; // white background and other objects: skip
        const int cls = other >= 40 ? -1 : (v > 200 ? 1 : (v >= 90 && v <= 160 ? 0 : -1));
        if (cls >= 0 && cls != last) {
            ++runs;
            last = cls;
        }
    }
    return runs;
}

TEST(TestStylePlugin, RendersPerObjectThroughTheRenderToolAndItsKeyBitsReachSpecialize) {
    test::StripesStyle::specialized = 0;
    render_tool::Options opt;
    opt.scene = write_level().string();
    opt.width = 480;
    opt.height = 270;
    opt.validate = true;
    opt.style_given = false;
    opt.out = test::unique_temp("stripes.png").string();
    ASSERT_EQ(render_tool::run(opt, plugins), 0);
    const test::RgbaImage img = test::load_rgba(opt.out);
    ASSERT_GT(img.width, 0) << opt.out;
    EXPECT_EQ(bands(img, 0), 6) << "the red sphere shows its six bands";
    EXPECT_EQ(bands(img, 2), 3) << "the blue sphere shows its three bands";
    const std::uint64_t bits = test::StripesStyle::specialized.load();
    EXPECT_NE(bits & (1u << 6), 0u) << "key bits 6 reached specialize()";
    EXPECT_NE(bits & (1u << 3), 0u) << "key bits 3 reached specialize()";
    std::filesystem::remove(opt.scene);
    if (!HasFailure()) {
        std::filesystem::remove(opt.out);
    }
}

TEST(TestStylePlugin, KeyBitsComeFromItsParamsComponent) {
    test::StripesStyle style;
    ecs::World world;
    const ecs::Entity a = world.create();
    const ecs::Entity b = world.create();
    world.emplace<test::StripeParams>(a, test::StripeParams{9, glm::vec3(0.5f)});
    EXPECT_EQ(style.key_bits(world, a), 9u);
    EXPECT_EQ(style.key_bits(world, b), 4u) << "no params: the defaults";
    render::PipelineKey key;
    key.style_bits = 9;
    const gpu::PipelineDesc d = style.specialize(key, render::SceneTargets{});
    ASSERT_EQ(d.spec_constants.back().id, 0u);
    EXPECT_EQ(d.spec_constants.back().value, 9u);
    render::StyleData data{};
    style.write_object(world, a, data);
    EXPECT_EQ(data[0], glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
}

TEST(TestStylePlugin, BadParametersAreRefusedWithTheFileAndPointer) {
    for (const json& bad : {json(2.7), json(1), json(99), json("six")}) {
        render_tool::Options opt;
        opt.scene = write_level(bad).string();
        opt.out = test::unique_temp("bad.png").string();
        opt.width = 64;
        opt.height = 36;
        ::testing::internal::CaptureStderr();
        const int code = render_tool::run(opt, plugins);
        const std::string err = ::testing::internal::GetCapturedStderr();
        EXPECT_EQ(code, 2) << bad.dump();
        EXPECT_NE(
            err.find("/objects/0/stripes: must be an integer from 2 to 32, got " + bad.dump()),
            std::string::npos)
            << err;
        EXPECT_NE(err.find(std::filesystem::path(opt.scene).filename().string()), std::string::npos)
            << err;
        EXPECT_FALSE(std::filesystem::exists(opt.out));
        std::filesystem::remove(opt.scene);
    }
}

TEST(TestStylePlugin, AppearsByNameInTheCaptureReport) {
    capture::Options opt;
    opt.scene = write_level().string();
    opt.frames = 3;
    opt.warmup = 1;
    opt.rounds = 1;
    opt.width = 96;
    opt.height = 54;
    opt.validate = true;
    const std::vector<std::string> measured = {"plain", "test-stripes"};
    capture::Progress progress("test", false);
    std::atomic<bool> stop{false};
    auto result = capture::run_capture(opt, measured, progress, stop, plugins);
    ASSERT_TRUE(result) << result.error().message;
    EXPECT_EQ(result->pipelines_during, 0u) << "nothing compiled in measured frames";
    const std::filesystem::path dir = test::unique_temp("stripes-report");
    auto folder = capture::ReportFolder::open(dir);
    ASSERT_TRUE(folder) << folder.error().message;
    ASSERT_TRUE(capture::write_report(*folder, *result));
    std::ifstream in(dir / "report.json");
    const json report = json::parse(in);
    std::set<std::string> styles;
    for (const json& s : report["styles"]) {
        styles.insert(s.is_string() ? s.get<std::string>() : s.value("name", ""));
    }
    EXPECT_TRUE(styles.count("test-stripes")) << report["styles"].dump();
    EXPECT_TRUE(std::filesystem::exists(dir / capture::screenshot_name("test-stripes")))
        << "the style's screenshot is in the report";
    std::filesystem::remove_all(dir);
    std::filesystem::remove(opt.scene);
}

} // namespace
