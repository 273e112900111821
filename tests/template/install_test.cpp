// The path a new team takes (docs/template.md), end to end: install Inkwell into a temporary
// prefix, move the prefix (the package is relocatable), scaffold a game with scripts/new-game,
// configure it with nothing but CMAKE_PREFIX_PATH, build it with Inkwell's warning flags, run its
// own tests with its README's command, and run it headless for 10 frames on the validation
// layer. Under strace (when it can trace) no file of Inkwell's source or build tree is opened.
#include <ink/test/rgba_image.hpp>
#include <ink/test/tool_process.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path SOURCE = fs::path(INK_SOURCE_DIR);
const fs::path BUILD = fs::path(INK_BINARY_DIR);

std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
        ++n;
    }
    return n;
}

// Runs `commands` with bash in `cwd`, as a user's shell would, without the variables ctest sets
// for Inkwell's own tests (they point into the build tree) and with the cmake that built Inkwell
// first on PATH.
ink::test::ToolResult shell(const fs::path& cwd, const std::string& commands) {
    static int serial = 0;
    const fs::path script = ink::test::unique_temp("step-" + std::to_string(++serial) + ".sh");
    std::ofstream(script) << "set -eo pipefail\n"
                          << "unset INK_SHADER_DIR INK_ASSET_DIR CMAKE_PREFIX_PATH Inkwell_DIR\n"
                          << "export PATH=\"" << fs::path(INK_CMAKE_COMMAND).parent_path().string()
                          << ":$PATH\"\n"
                          << "cd '" << cwd.string() << "'\n"
                          << commands << "\n";
    ink::test::ToolResult r = ink::test::run_tool("bash", script.string());
    fs::remove(script);
    std::printf("[%5.1f s] %s\n", r.seconds, commands.c_str());
    return r;
}

// Whether strace can trace a child here (containers may forbid ptrace).
bool strace_works() {
    return std::system("strace -f -qq -o /dev/null true >/dev/null 2>&1") == 0;
}

// Lines of `trace` that name a path in Inkwell's source or build tree.
std::vector<std::string> lines_naming_inkwell_trees(const std::string& trace) {
    std::vector<std::string> hits;
    std::istringstream in(trace);
    for (std::string line; std::getline(in, line);) {
        if (line.find(SOURCE.string() + "/") != std::string::npos ||
            line.find(BUILD.string() + "/") != std::string::npos) {
            hits.push_back(line);
        }
    }
    return hits;
}

// The first ```sh block of a README, one command per line.
std::vector<std::string> first_commands(const std::string& readme) {
    std::vector<std::string> commands;
    std::istringstream in(readme);
    bool inside = false;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("```", 0) == 0) {
            if (inside) {
                break;
            }
            inside = line == "```sh";
            continue;
        }
        if (inside) {
            commands.push_back(line);
        }
    }
    return commands;
}

struct TempDir {
    fs::path path = ink::test::unique_temp("install");
    TempDir() { fs::create_directories(path); }
    ~TempDir() {
        if (!::testing::Test::HasFailure()) {
            fs::remove_all(path);
        } else {
            std::printf("kept for inspection: %s\n", path.string().c_str());
        }
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
};

TEST(Install, ScaffoldedGameBuildsAgainstTheInstalledPackageAloneAndRunsHeadless) {
    ASSERT_TRUE(fs::exists(BUILD / "bin" / "inkwell-render"))
        << "install_tests installs the whole build: build everything first (scripts/build)";
    TempDir tmp;
    ASSERT_EQ(tmp.path.string().rfind(SOURCE.string() + "/", 0), std::string::npos)
        << "the temp folder must lie outside Inkwell's tree for this test to mean anything";

    // 1. Install, then move the prefix: nothing may depend on where it was installed.
    const fs::path staged = tmp.path / "staged";
    const fs::path prefix = tmp.path / "inkwell";
    auto installed = shell(tmp.path, "cmake --install '" + BUILD.string() + "' --prefix '" +
                                         staged.string() + "'");
    ASSERT_EQ(installed.code, 0) << installed.all();
    fs::rename(staged, prefix);
    for (const char* file :
         {"lib/cmake/Inkwell/InkwellConfig.cmake", "lib/cmake/Inkwell/InkwellConfigVersion.cmake",
          "lib/cmake/Inkwell/InkwellTargets.cmake", "lib/libink_core.a", "lib/libink_styles.a",
          "include/ink/app/app.hpp", "include/ink/styles/builtin.hpp", "bin/inkwell-render",
          "bin/inkwell-capture", "bin/inkwell-tam", "share/inkwell/shaders/cel.frag.spv",
          "share/inkwell/shaders/mesh.vert.spv", "share/inkwell/assets/styles/cel-hsl-paper.json",
          "share/inkwell/assets/levels/demo.json"}) {
        EXPECT_TRUE(fs::is_regular_file(prefix / file)) << file;
    }
    EXPECT_TRUE(fs::is_directory(prefix / "share/inkwell/assets/tams/hatch"));
    EXPECT_FALSE(fs::exists(prefix / "share/inkwell/shaders/test_stripes.frag.spv"))
        << "test shaders are not installed";
    // No installed file names the build tree or the source tree's data folders.
    for (const auto& e : fs::recursive_directory_iterator(prefix)) {
        if (!e.is_regular_file()) {
            continue;
        }
        const std::string bytes = read_file(e.path());
        for (const fs::path& tree : {BUILD, SOURCE / "assets"}) {
            EXPECT_EQ(bytes.find(tree.string()), std::string::npos)
                << e.path() << " names " << tree;
        }
    }

    // 2. Scaffold.
    const fs::path game = tmp.path / "inkjet";
    auto scaffolded =
        shell(tmp.path, "'" + (SOURCE / "scripts" / "new-game").string() + "' inkjet '" +
                            game.string() + "' --inkwell '" + prefix.string() + "'");
    ASSERT_EQ(scaffolded.code, 0) << scaffolded.all();

    // 3. Configure and build with the README's first two commands, as they are written.
    const std::vector<std::string> commands = first_commands(read_file(game / "README.md"));
    ASSERT_EQ(commands.size(), 2u);
    EXPECT_EQ(commands[0], "cmake --preset release -DCMAKE_PREFIX_PATH=" + prefix.string());
    EXPECT_EQ(commands[1], "cmake --build --preset release && build/bin/inkjet");
    auto configured = shell(game, commands[0]);
    ASSERT_EQ(configured.code, 0) << configured.all();
    const std::string cache = read_file(game / "build" / "CMakeCache.txt");
    EXPECT_NE(cache.find("Inkwell_DIR:PATH=" + (prefix / "lib/cmake/Inkwell").string()),
              std::string::npos);
    EXPECT_EQ(cache.find(SOURCE.string() + "/"), std::string::npos)
        << "the game's configuration names Inkwell's source or build tree";
    const std::string build_only = commands[1].substr(0, commands[1].find(" && "));
    auto built = shell(game, build_only + " 2>&1");
    ASSERT_EQ(built.code, 0) << built.all();
    // The game's three sources compile under Inkwell's warning flags (-Werror), and nothing of
    // Inkwell is rebuilt.
    EXPECT_EQ(count(built.out, "Building CXX object"), 3u) << built.out;
    EXPECT_EQ(count(built.out, "warning:"), 0u) << built.out;
    EXPECT_NE(read_file(game / "build" / "compile_commands.json").find("-Werror"),
              std::string::npos);

    // 4. The game's own tests, with the README's command.
    const std::string readme = read_file(game / "README.md");
    ASSERT_NE(readme.find("\nctest --preset release\n"), std::string::npos) << readme;
    auto tested = shell(game, "ctest --preset release");
    EXPECT_EQ(tested.code, 0) << tested.all();
    EXPECT_NE(tested.out.find("100% tests passed, 0 tests failed out of 2"), std::string::npos)
        << tested.out;

    // 5. Headless, 10 frames, validation on; the files it opens.
    const bool trace = strace_works();
    if (!trace) {
        std::printf("strace cannot trace here: the opened-files check is skipped\n");
    }
    const fs::path frame = tmp.path / "frame.png";
    const fs::path trace_file = tmp.path / "game.strace";
    const std::string tracer =
        trace ? "strace -f -qq -e trace=%file -o '" + trace_file.string() + "' " : "";
    auto ran = shell(game, "INK_LOG_LEVEL=debug " + tracer +
                               "build/bin/inkjet --headless --frames 10 --validate --width 640 "
                               "--height 360 --out '" +
                               frame.string() + "'");
    ASSERT_EQ(ran.code, 0) << ran.all();
    // --validate makes any validation warning or error exit 1; none is logged either.
    EXPECT_EQ(count(ran.err, "W [vk]") + count(ran.err, "E [vk]"), 0u) << ran.err;
    EXPECT_NE(ran.err.find("shaders from " + (prefix / "share/inkwell/shaders").string()),
              std::string::npos)
        << ran.err;
    EXPECT_NE(ran.err.find("assets from " + (prefix / "share/inkwell/assets").string()),
              std::string::npos);
    const ink::test::RgbaImage image = ink::test::load_rgba(frame);
    ASSERT_EQ(image.width, 640);
    ASSERT_EQ(image.height, 360);
    std::size_t drawn = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            drawn += p[0] + p[1] + p[2] < 3 * 250 ? 1 : 0;
        }
    }
    EXPECT_GT(drawn, static_cast<std::size_t>(image.width * image.height / 10))
        << "the scene covers part of the frame";
    if (trace) {
        const std::string opened = read_file(trace_file);
        // cel.frag.spv or one of its varying sets (cel.frag.v4.spv, ...).
        EXPECT_NE(opened.find((prefix / "share/inkwell/shaders/cel.frag.").string()),
                  std::string::npos)
            << "the trace shows the shaders read from the prefix";
        const std::vector<std::string> hits = lines_naming_inkwell_trees(opened);
        EXPECT_TRUE(hits.empty()) << hits.size() << " calls name Inkwell's trees, first: "
                                  << (hits.empty() ? "" : hits.front());
    }

    // 6. The installed tool finds the installed data from its own folder.
    const fs::path tool_out = tmp.path / "tool.png";
    auto tool = shell(
        tmp.path, tracer + "'" + (prefix / "bin" / "inkwell-render").string() + "' --scene '" +
                      (prefix / "share/inkwell/assets/scenes/style-mix.gltf").string() +
                      "' --width 320 --height 180 --validate --out '" + tool_out.string() + "'");
    ASSERT_EQ(tool.code, 0) << tool.all();
    EXPECT_EQ(ink::test::load_rgba(tool_out).width, 320);
    if (trace) {
        const std::vector<std::string> hits = lines_naming_inkwell_trees(read_file(trace_file));
        EXPECT_TRUE(hits.empty()) << hits.size() << " calls name Inkwell's trees, first: "
                                  << (hits.empty() ? "" : hits.front());
    }
}

} // namespace
