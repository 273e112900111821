// report.html in a real browser: headless Chromium (Debian's `chromium`) loads the page from
// disk, offline, and takes a screenshot that must show the charts. Skips where Chromium is not
// installed (CI does not install it); docs/capture.md describes the same check by hand.
#include "capture_test_support.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <set>
#include <sys/wait.h>

namespace {

using namespace ink::capture_test;

constexpr const char* CHROMIUM = "/usr/bin/chromium";

// Pixels within `tolerance` of an sRGB colour.
std::size_t pixels_near(const Image& img, int r, int g, int b, int tolerance = 12) {
    std::size_t n = 0;
    for (std::size_t i = 0; i + 3 < img.rgba.size(); i += 4) {
        n += std::abs(img.rgba[i] - r) <= tolerance && std::abs(img.rgba[i + 1] - g) <= tolerance &&
                     std::abs(img.rgba[i + 2] - b) <= tolerance
                 ? 1
                 : 0;
    }
    return n;
}

TEST(CaptureHtml, OpensInHeadlessChromiumAndShowsTheCharts) {
    if (!fs::exists(CHROMIUM)) {
        GTEST_SKIP() << CHROMIUM << " not installed (apt-get install chromium); see "
                     << "docs/capture.md for the manual check";
    }
    const std::vector<std::string> styles = three_styles();
    const fs::path base = fresh_dir("html");
    const fs::path report = base / "report";
    std::string err;
    const int code = run_tool("--styles " + comma_list(styles) +
                                  " --rounds 2 --frames 8 --warmup 2 --width 160 --height 90 "
                                  "--out " +
                                  report.string(),
                              nullptr, &err);
    if (code != 0 && no_device(err)) {
        GTEST_SKIP() << err;
    }
    ASSERT_EQ(code, 0) << err;

    // A new, empty profile; nothing that would go to the network.
    const fs::path profile = base / "profile";
    fs::create_directories(profile);
    const fs::path shot = base / "report.png";
    const fs::path log = base / "chromium.log";
    const std::string cmd =
        std::string("timeout 240 ") + CHROMIUM +
        " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
        " --disable-background-networking --disable-component-update --disable-sync"
        " --user-data-dir=" +
        profile.string() + " --screenshot=" + shot.string() + " --window-size=1280,2000 file://" +
        (report / "report.html").string() + " >" + log.string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    const std::string output = read_bytes(log);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << output;
    EXPECT_EQ(output.find("Page load failed"), std::string::npos) << output;
    ASSERT_TRUE(fs::exists(shot)) << output;

    const Image img = load_png(shot);
    ASSERT_EQ(img.width, 1280);
    ASSERT_EQ(img.height, 2000);
    std::set<std::uint32_t> colours;
    std::size_t background = 0;
    for (std::size_t i = 0; i + 3 < img.rgba.size(); i += 4) {
        colours.insert(std::uint32_t{img.rgba[i]} << 16 | std::uint32_t{img.rgba[i + 1]} << 8 |
                       img.rgba[i + 2]);
        background += img.rgba[i] == img.rgba[0] && img.rgba[i + 1] == img.rgba[1] &&
                              img.rgba[i + 2] == img.rgba[2]
                          ? 1
                          : 0;
    }
    EXPECT_GT(colours.size(), 200u) << "not blank: text, charts and screenshots";
    EXPECT_LT(background, img.rgba.size() / 4 * 9 / 10) << "more than the page background";
    // Each style's colour (svg_charts.cpp) fills its ratio bar and draws its frame-time line
    // and swatches. How many pixels depends on the measured ratios, so only "clearly present".
    EXPECT_GT(pixels_near(img, 0x4c, 0x5b, 0x75), 150u) << "plain's bar and line";
    EXPECT_GT(pixels_near(img, 0xc8, 0x55, 0x3d), 150u) << "the second style's bar and line";
    if (styles.size() > 2) {
        EXPECT_GT(pixels_near(img, 0x2a, 0x7f, 0x8e), 150u) << "the third style's bar and line";
    }
    fs::remove_all(base);
}

} // namespace
