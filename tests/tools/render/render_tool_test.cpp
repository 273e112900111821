// End-to-end tests of inkwell-render: the binary as a user runs it, the PNG as a user sees it.
#include <ink/test/rgba_image.hpp>
#include <ink/test/tool_process.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path TOOL = ink::test::tool_path("inkwell-render");

// Runs the tool; `output` gets stdout and stderr together.
int run(const std::string& args, std::string* output = nullptr) {
    const ink::test::ToolResult r = ink::test::run_tool(TOOL, args);
    if (output != nullptr) {
        *output = r.all();
    }
    return r.code;
}

using Image = ink::test::RgbaImage;
using ink::test::load_rgba;
using ink::test::unique_temp;

TEST(RenderTool, TorusIsLitFromTheLightsSideOnAWhiteBackground) {
    const fs::path out = unique_temp("torus.png");
    fs::remove(out);
    std::string log;
    ASSERT_EQ(run("--mesh torus --width 1280 --height 720 --validate --out " + out.string(), &log),
              0)
        << log;
    EXPECT_NE(log.find(out.string()), std::string::npos) << "prints the path it wrote";
    const Image img = load_rgba(out);
    ASSERT_EQ(img.width, 1280);
    ASSERT_EQ(img.height, 720);
    // Background where there is no geometry: the corners are paper white.
    for (auto [x, y] : {std::pair{0, 0}, {1279, 0}, {0, 719}, {1279, 719}}) {
        const std::uint8_t* p = img.at(x, y);
        EXPECT_EQ(p[0] + p[1] + p[2], 3 * 255) << x << "," << y;
    }
    // Torus pixels: anything not paper white. The key light is up and to the left.
    double left = 0;
    double right = 0;
    std::size_t left_n = 0;
    std::size_t right_n = 0;
    std::size_t black = 0;
    int min_x = img.width;
    int max_x = 0;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            const std::uint8_t* p = img.at(x, y);
            if (p[0] == 255 && p[1] == 255 && p[2] == 255) {
                continue;
            }
            const double luma = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
            black += (p[0] == 0 && p[1] == 0 && p[2] == 0) ? 1 : 0;
            min_x = std::min(min_x, x);
            max_x = std::max(max_x, x);
            if (x < img.width / 2) {
                left += luma;
                ++left_n;
            } else {
                right += luma;
                ++right_n;
            }
        }
    }
    const std::size_t covered = left_n + right_n;
    EXPECT_GT(covered, static_cast<std::size_t>(img.width * img.height / 20)) << "torus visible";
    EXPECT_LT(covered, static_cast<std::size_t>(img.width * img.height / 2)) << "and framed";
    EXPECT_EQ(black, 0u) << "no NaN (NaN turns into black) and no unlit holes";
    ASSERT_GT(left_n, 0u);
    ASSERT_GT(right_n, 0u);
    EXPECT_GT(left / static_cast<double>(left_n), right / static_cast<double>(right_n) + 10.0)
        << "the side facing the light is brighter";
    EXPECT_LT(std::abs((min_x + max_x) / 2 - img.width / 2), img.width / 10) << "centred";
}

TEST(RenderTool, BadArgumentsExitWithTwoAndOneLine) {
    std::string log;
    EXPECT_EQ(run("--mesh teapot --out " + unique_temp("x.png").string(), &log), 2);
    EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << log;
    EXPECT_EQ(run("--width 0", &log), 2);
    EXPECT_EQ(run("--no-such-flag", &log), 2);
    EXPECT_EQ(run("--style no-such-style --out " + unique_temp("x.png").string(), &log), 2);
    EXPECT_NE(log.find("no-such-style"), std::string::npos) << log;
    EXPECT_NE(log.find("registered: plain|cel-rgb|cel-hsl|cel-bands"), std::string::npos)
        << "the message lists the registered styles: " << log;
}

// Issue 13: validation turned on through the loader's environment variable as well as --validate:
// the loader's notes about the variable are not validation messages.
TEST(RenderTool, ValidateWithVkInstanceLayersSet) {
    const fs::path out = unique_temp("layers.png");
    const ink::test::ToolResult r = ink::test::run_tool(
        TOOL, "--mesh sphere --width 48 --height 48 --validate --out " + out.string(),
        "VK_INSTANCE_LAYERS=VK_LAYER_KHRONOS_validation");
    EXPECT_EQ(r.code, 0) << r.all();
    EXPECT_EQ(r.all().find("validation messages"), std::string::npos) << r.all();
    EXPECT_TRUE(fs::exists(out));
    fs::remove(out);
}

// Issue 13: numeric flags refuse NaN and infinities (--falloff-k nan was accepted, -1 printed a
// 300-digit range) and print ranges people can read.
TEST(RenderTool, NumericFlagsRefuseNanAndInfinityWithReadableRanges) {
    const fs::path out = unique_temp("numeric.png");
    for (const char* flag :
         {"--falloff-k nan", "--falloff-k inf", "--falloff-k -1", "--falloff-k -inf", "--width nan",
          "--height inf", "--shades nan", "--shades 1e400", "--shades 2.5"}) {
        std::string log;
        EXPECT_EQ(run(std::string(flag) + " --mesh cube --out " + out.string(), &log), 2) << flag;
        EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << log;
        EXPECT_LT(log.size(), 160u) << "a range people can read: " << log;
        EXPECT_NE(log.find("must be a"), std::string::npos) << flag << ": " << log;
    }
    EXPECT_FALSE(fs::exists(out));
}

// Issue 13: a lost GPU device ends the tool with one clear line and exit code 3, promptly.
TEST(RenderTool, DeviceLostExitsWithThreeAndOneLine) {
    const fs::path out = unique_temp("lost.png");
    const ink::test::ToolResult r =
        ink::test::run_tool(TOOL, "--mesh sphere --width 48 --height 48 --out " + out.string(),
                            "INK_INJECT_DEVICE_LOST=1");
    EXPECT_EQ(r.code, 3) << r.all();
    // One message (the info line naming the device may come before it).
    const auto first = r.err.find("device was lost");
    ASSERT_NE(first, std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("device was lost", first + 1), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("\ninkwell-render: the GPU device was lost"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.back(), '\n');
    EXPECT_EQ(r.err.find('\n', r.err.find("inkwell-render: the GPU")), r.err.size() - 1)
        << "the message is the last line";
    EXPECT_FALSE(fs::exists(out));
}

TEST(RenderTool, UnwritableOutputExitsWithTwoAndWritesNothing) {
    std::string log;
    EXPECT_EQ(run("--mesh cube --out /nonexistent-dir/x.png", &log), 2);
    EXPECT_NE(log.find("/nonexistent-dir"), std::string::npos) << log;
    EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << log;
    const fs::path dir = unique_temp("is-a-dir.png");
    fs::create_directories(dir);
    EXPECT_EQ(run("--mesh cube --out " + dir.string(), &log), 2);
    fs::remove_all(dir);
}

// Pixels in the outline colour and pixels of the object (neither paper white nor outline).
struct Coverage {
    std::size_t outline = 0;
    std::size_t object = 0;
    // Width of the outline band around a disc-shaped object, from the two areas.
    [[nodiscard]] double band() const {
        const double pi = 3.14159265358979;
        return std::sqrt(static_cast<double>(outline + object) / pi) -
               std::sqrt(static_cast<double>(object) / pi);
    }
};

Coverage coverage(const Image& img, int r, int g, int b) {
    Coverage c;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            const std::uint8_t* p = img.at(x, y);
            if (std::abs(p[0] - r) <= 3 && std::abs(p[1] - g) <= 3 && std::abs(p[2] - b) <= 3) {
                ++c.outline;
            } else if (p[0] < 250 || p[1] < 250 || p[2] < 250) {
                ++c.object;
            }
        }
    }
    return c;
}

// Renders with `args` into a fresh PNG and reads it back.
Image render(const std::string& args) {
    const fs::path out = unique_temp("outline.png");
    std::string log;
    EXPECT_EQ(run(args + " --validate --out " + out.string(), &log), 0) << log;
    Image img = load_rgba(out);
    fs::remove(out);
    return img;
}

TEST(RenderTool, OutlineFlagsGiveEveryObjectThatOutline) {
    const std::string sphere = "--mesh sphere --width 320 --height 240 --distance 6 --fov 40";
    const Coverage none = coverage(render(sphere + " --outline none"), 255, 0, 255);
    EXPECT_EQ(none.outline, 0u);
    EXPECT_GT(none.object, 2000u);
    const Coverage hull = coverage(
        render(sphere + " --outline hull --outline-width 3 --outline-color ff00ff"), 255, 0, 255);
    EXPECT_NEAR(hull.band(), 3.0, 0.5) << "a 3 px band around the sphere";
    EXPECT_NEAR(static_cast<double>(hull.object), static_cast<double>(none.object),
                static_cast<double>(none.object) * 0.02)
        << "and none over it";
    const Coverage wide = coverage(
        render(sphere + " --outline hull --outline-width 6 --outline-color ff00ff"), 255, 0, 255);
    EXPECT_NEAR(wide.band(), 6.0, 0.5);
    const Coverage edges =
        coverage(render(sphere + " --outline edges --outline-color 00ff00"), 0, 255, 0);
    EXPECT_GT(edges.outline, 200u) << "lines in the colour given";
    const Coverage colour = coverage(
        render(sphere + " --outline edges --edges colour --outline-color 00ff00"), 0, 255, 0);
    EXPECT_GT(colour.outline, 200u) << "Sobel on the colour image finds the silhouette too";
}

TEST(RenderTool, OutlineFlagsReplaceOrRemoveTheScenesOwn) {
    const fs::path level = unique_temp("outlined.json");
    std::ofstream(level) << R"({"inkwell_level": 1, "objects": [{"mesh": "sphere",
        "outline": {"method": "hull", "width": 2, "color": [1, 0, 1]}}]})";
    const std::string args = "--scene " + level.string() + " --width 320 --height 240";
    const Coverage own = coverage(render(args), 255, 0, 255);
    EXPECT_NEAR(own.band(), 2.0, 0.5) << "the level's outline";
    EXPECT_EQ(coverage(render(args + " --outline none"), 255, 0, 255).outline, 0u)
        << "--outline none removes it";
    EXPECT_NEAR(coverage(render(args + " --outline-width 5"), 255, 0, 255).band(), 5.0, 0.5)
        << "--outline-width alone changes the object's own outline";
    EXPECT_GT(coverage(render(args + " --outline-color 00ff00"), 0, 255, 0).outline, 500u);
    fs::remove(level);
}

TEST(RenderTool, CameraFlagsPlaceAnOrbitCamera) {
    const std::string sphere = "--mesh sphere --width 320 --height 240";
    // A sphere of radius 1 at distance d fills a disc of radius tan(asin(1/d)) / tan(fov/2).
    const auto radius = [](const Image& img) {
        return std::sqrt(static_cast<double>(coverage(img, 255, 0, 255).object) / 3.14159265);
    };
    const double near = radius(render(sphere + " --distance 5 --fov 40"));
    const double far = radius(render(sphere + " --distance 10 --fov 40"));
    const double wide = radius(render(sphere + " --distance 5 --fov 80"));
    const auto expected = [](double d, double fov_deg) {
        return std::tan(std::asin(1.0 / d)) / std::tan(fov_deg * 3.14159265 / 360.0) * 120.0;
    };
    EXPECT_NEAR(near, expected(5, 40), 1.5);
    EXPECT_NEAR(far, expected(10, 40), 1.5);
    EXPECT_NEAR(wide, expected(5, 80), 1.5);
    // The angles turn the view: a torus seen from above is a ring, seen edge-on a band.
    const Coverage above =
        coverage(render("--mesh torus --width 320 --height 240 --elevation 89"), 255, 0, 255);
    const Coverage side = coverage(
        render("--mesh torus --width 320 --height 240 --elevation 0 --azimuth 90"), 255, 0, 255);
    EXPECT_GT(above.object, side.object * 2);
}

TEST(RenderTool, BadOutlineArgumentsExitWithTwoAndOneLine) {
    std::string log;
    EXPECT_EQ(run("--mesh cube --outline hull --outline-color 12zz45 --out " +
                      unique_temp("x.png").string(),
                  &log),
              2);
    EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << log;
    EXPECT_NE(log.find("--outline-color 12zz45"), std::string::npos) << log;
    EXPECT_EQ(run("--mesh cube --outline glow", &log), 2);
    EXPECT_EQ(run("--mesh cube --edges sobel", &log), 2);
    EXPECT_EQ(run("--mesh cube --fov 0", &log), 2);
    EXPECT_EQ(run("--mesh cube --distance -1", &log), 2);
}

TEST(RenderTool, HelpDocumentsEveryFlag) {
    std::string help;
    ASSERT_EQ(run("--help", &help), 0);
    for (const char* flag :
         {"--scene", "--mesh", "--style", "--shades", "--outline", "--width", "--height", "--hud",
          "--out", "--validate", "--device", "--outline-width", "--outline-color", "--edges",
          "--distance", "--fov", "--azimuth", "--elevation"}) {
        EXPECT_NE(help.find(flag), std::string::npos) << flag;
    }
}

TEST(RenderTool, EveryBuiltInMeshRenders) {
    for (const char* mesh : {"sphere", "torus", "cube", "plane"}) {
        const fs::path out = unique_temp(std::string(mesh) + ".png");
        std::string log;
        ASSERT_EQ(run(std::string("--mesh ") + mesh + " --width 160 --height 90 --validate --out " +
                          out.string(),
                      &log),
                  0)
            << log;
        const Image img = load_rgba(out);
        ASSERT_EQ(img.width, 160);
        std::size_t covered = 0;
        for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
            covered += (img.rgba[i] != 255 || img.rgba[i + 1] != 255) ? 1 : 0;
        }
        EXPECT_GT(covered, 160u * 90u / 30u) << mesh;
    }
}

// assets/scenes/style-mix.gltf styles each sphere in its node extras: plain, cel-rgb, cel-hsl,
// cel-bands from left to right, on a plain ground. At 960x400 the columns left of x = 400 hold
// the ground and the plain sphere only (the cel-rgb sphere starts near x = 415).
TEST(RenderTool, SceneNodeExtrasMixStyles) {
    const std::string scene = std::string(INK_SOURCE_DIR) + "/assets/scenes/style-mix.gltf";
    const std::string size = " --width 960 --height 400 --validate --out ";
    std::map<std::string, Image> images;
    for (const std::string style : {"", "plain", "cel-rgb"}) {
        const fs::path out = unique_temp("style-mix-" + (style.empty() ? "own" : style) + ".png");
        const std::string flag = style.empty() ? "" : " --style " + style;
        std::string log;
        ASSERT_EQ(run("--scene " + scene + flag + size + out.string(), &log), 0) << log;
        images[style] = load_rgba(out);
        ASSERT_EQ(images[style].width, 960);
        fs::remove(out);
    }
    auto differing = [](const Image& a, const Image& b, int x_begin, int x_end) {
        std::size_t n = 0;
        for (int y = 0; y < a.height; ++y) {
            for (int x = x_begin; x < x_end; ++x) {
                n += std::memcmp(a.at(x, y), b.at(x, y), 3) != 0 ? 1 : 0;
            }
        }
        return n;
    };
    const Image& own = images[""];
    std::size_t drawn_left = 0;
    for (int y = 0; y < own.height; ++y) {
        for (int x = 0; x < 400; ++x) {
            drawn_left += own.at(x, y)[0] + own.at(x, y)[1] + own.at(x, y)[2] != 3 * 255 ? 1 : 0;
        }
    }
    EXPECT_GT(drawn_left, 2000u) << "the ground and the plain sphere are in the left columns";
    EXPECT_EQ(differing(own, images["plain"], 0, 400), 0u) << "plain nodes stay plain";
    EXPECT_GT(differing(own, images["plain"], 400, 960), 2000u) << "the cel nodes are not plain";
    EXPECT_GT(differing(own, images["cel-rgb"], 400, 960), 2000u)
        << "cel-hsl and cel-bands nodes are not cel-rgb";
}

// A scene whose extras name a style nobody registered is refused with the registered ones.
TEST(RenderTool, SceneWithAnUnknownStyleIsRefused) {
    std::ifstream in(std::string(INK_SOURCE_DIR) + "/assets/scenes/style-mix.gltf");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string from = "\"style\": \"cel-bands\"";
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos);
    text.replace(at, from.size(), "\"style\": \"toon\"");
    const fs::path scene = unique_temp("toon.gltf");
    std::ofstream(scene) << text;
    const fs::path out = unique_temp("toon.png");
    std::string log;
    EXPECT_EQ(run("--scene " + scene.string() + " --out " + out.string(), &log), 2);
    EXPECT_NE(log.find("unknown style \"toon\" (registered: plain, cel-rgb"), std::string::npos)
        << log;
    EXPECT_FALSE(fs::exists(out));
    fs::remove(scene);
}

} // namespace
