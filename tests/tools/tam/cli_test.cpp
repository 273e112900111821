// inkwell-tam end to end: flags, exit codes, output folder, summary line.
#include <ink/tam/tam.hpp>
#include <ink/test/tool_process.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

using ToolRun = ink::test::ToolResult;

ToolRun run(const std::string& args) {
    return ink::test::run_tool(ink::test::tool_path("inkwell-tam"), args);
}

int lines(const std::string& s) {
    int n = 0;
    for (char c : s) {
        n += c == '\n';
    }
    return n;
}

TEST(InkwellTamCli, HelpDocumentsEveryFlag) {
    const ToolRun r = run("--help");
    EXPECT_EQ(r.code, 0);
    for (const char* flag :
         {"--out", "--style", "--tones", "--levels", "--size", "--candidates", "--seed", "--order",
          "hatch", "crosshatch", "stipple", "splotch", "forward", "reverse"}) {
        EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
    }
}

TEST(InkwellTamCli, BadArgumentsPrintOneLineAndExitTwo) {
    const fs::path out = fs::path(INK_BINARY_DIR) / "test-tam-cli" / "never";
    const std::string o = " --out " + out.string();
    const std::vector<std::string> cases = {
        "--style watercolor" + o, "--tones x" + o,        "--size 300" + o,
        "--levels 9" + o,         "--order sideways" + o, "--seed -1" + o,
        "--candidates",           "--frobnicate",         ""};
    for (const std::string& args : cases) {
        const ToolRun r = run(args);
        EXPECT_EQ(r.code, 2) << args;
        EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
        EXPECT_EQ(r.err.rfind("inkwell-tam: ", 0), 0u) << r.err;
    }
    EXPECT_FALSE(fs::exists(out));
}

// Issue 13: numeric flags refuse NaN and infinities with readable ranges, and --levels 99 (a
// shift past the int's width, which passed validation and aborted in the canvas) is refused.
TEST(InkwellTamCli, NumericFlagsRefuseNanInfinityAndHugeLevels) {
    const fs::path out = fs::path(INK_BINARY_DIR) / "test-tam-cli" / "numeric";
    for (const char* flag : {"--levels 99", "--levels 33", "--tones nan", "--size inf",
                             "--candidates -inf", "--tones 2.5"}) {
        const ToolRun r = run(std::string(flag) + " --out " + out.string());
        EXPECT_EQ(r.code, 2) << flag << ": " << r.err;
        EXPECT_EQ(lines(r.err), 1) << flag << ": " << r.err;
        EXPECT_NE(r.err.find("must be a"), std::string::npos) << flag << ": " << r.err;
    }
    EXPECT_FALSE(fs::exists(out));
}

TEST(InkwellTamCli, WritesTheFolderAndOneSummaryLine) {
    const fs::path out = fs::path(INK_BINARY_DIR) / "test-tam-cli" / "small";
    fs::remove_all(out);
    const ToolRun r =
        run("--out " + out.string() +
            " --style stipple --tones 3 --levels 2 --size 64 --candidates 50 --seed 9 "
            "--order=reverse");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(lines(r.out), 1) << r.out;
    EXPECT_EQ(r.out.find('\r'), std::string::npos) << "no progress bar when not a terminal";
    EXPECT_NE(r.out.find("stipple reverse"), std::string::npos) << r.out;
    auto tam = ink::tam::load_tam(out);
    ASSERT_TRUE(tam.ok()) << tam.error().message;
    EXPECT_EQ(tam->params.style, ink::tam::Style::Stipple);
    EXPECT_EQ(tam->params.order, ink::tam::Order::Reverse);
    EXPECT_EQ(tam->params.seed, 9u);
    EXPECT_TRUE(fs::exists(out / "tone0_32.png"));
    EXPECT_TRUE(fs::exists(out / "tone2_64.png"));
}

TEST(InkwellTamCli, UnwritableOutputFailsWithOneLine) {
    const fs::path blocker = fs::path(INK_BINARY_DIR) / "test-tam-cli" / "blocker-file";
    fs::create_directories(blocker.parent_path());
    std::FILE* f = std::fopen(blocker.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fclose(f);
    const ToolRun r =
        run("--out " + (blocker / "sub").string() + " --size 32 --levels 1 --tones 1");
    EXPECT_NE(r.code, 0);
    EXPECT_EQ(lines(r.err), 1) << r.err;
}

} // namespace
