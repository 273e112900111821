// inkwell-game in a window (run under Xvfb by scripts/test, with openbox so minimising really
// iconifies): a script of 300 frames that resizes, minimises and restores the window and
// presses the style, outline and HUD keys, with the validation layer on, exits 0 with no validation
// message (a 640x360 window, to be quick on lavapipe).
#include <ink/platform/window.hpp>
#include <ink/test/tool_process.hpp>
#include <ink/test/window_manager.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace {

using namespace ink;
namespace fs = std::filesystem;

TEST(GameWindow, ThreeHundredScriptedFramesWithResizeAndMinimiseExitCleanly) {
    if (!platform::display_available()) {
        GTEST_SKIP() << "no display (scripts/test runs window tests under Xvfb)";
    }
    test::WindowManager wm;
    const fs::path dir = test::unique_temp("game-window");
    fs::create_directories(dir);
    const fs::path script = dir / "window.txt";
    // 300 frames are 4.6875 simulated seconds (one 1/64 s step per frame).
    std::ofstream(script) << "0 press W\n"
                             "0.5 look 25 -5\n"
                             "0.7 press 3\n"
                             "0.8 press O\n"
                             "0.9 press H\n"
                             "1.0 resize 800 450\n"
                             "1.5 release W\n"
                             "1.6 minimize\n"
                             "2.2 restore\n"
                             "2.3 press H\n"
                             "2.4 press 0\n"
                             "2.5 press Shift\n"
                             "2.5 press W\n"
                             "3.0 resize 512 288\n"
                             "3.5 press Space\n"
                             "3.6 release Space\n"
                             "4.0 release W\n"
                             "10 quit\n";
    const fs::path trace = dir / "trace.csv";
    const test::ToolResult r = test::run_tool(
        test::tool_path("inkwell-game"),
        "--input " + script.string() +
            " --frames 300 --validate --width 640 --height 360 --trace " + trace.string());
    ASSERT_EQ(r.code, 0) << r.all();
    EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
    std::ifstream in(trace);
    const auto rows = std::count(std::istreambuf_iterator<char>(in), {}, '\n');
    EXPECT_EQ(rows, 301) << "header + one row per frame";
    fs::remove_all(dir);
}

TEST(GameWindow, RealTimeRunStepsByTheClockAndExitsCleanly) {
    if (!platform::display_available()) {
        GTEST_SKIP() << "no display (scripts/test runs window tests under Xvfb)";
    }
    test::WindowManager wm;
    const fs::path trace = test::unique_temp("game-live.csv");
    const test::ToolResult r =
        test::run_tool(test::tool_path("inkwell-game"),
                       "--frames 60 --validate --width 640 --height 360 --trace " + trace.string());
    ASSERT_EQ(r.code, 0) << r.all();
    std::ifstream in(trace);
    const auto rows = std::count(std::istreambuf_iterator<char>(in), {}, '\n') - 1;
    // Real time: 0 to 8 fixed steps per frame, as many as the frames' durations hold.
    EXPECT_GT(rows, 0);
    EXPECT_LE(rows, 60 * 8);
    EXPECT_LE(static_cast<double>(rows) / 64.0, r.seconds) << "simulated time never runs ahead";
    fs::remove(trace);
}

} // namespace
