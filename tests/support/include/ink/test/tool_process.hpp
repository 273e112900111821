#pragma once
// Running a built tool as a user does, from tests: exit code, stdout and stderr apart, time.
// Every name is unique to the process and call (ctest runs tests in parallel processes).

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace ink::test {

/// What a tool run returned.
struct ToolResult {
    int code = -1;   ///< exit code, or 128 + signal
    std::string out; ///< stdout
    std::string err; ///< stderr
    double seconds = 0.0;
    /// stdout then stderr, for failure messages.
    [[nodiscard]] std::string all() const { return out + err; }
};

/// A path under the temp folder unique to this process and call, ending in `tag`.
inline std::filesystem::path unique_temp(const std::string& tag) {
    static int counter = 0;
    return std::filesystem::temp_directory_path() / ("inkwell-test-" + std::to_string(::getpid()) +
                                                     "-" + std::to_string(++counter) + "-" + tag);
}

/// The built executable `name` in the build tree's bin/.
inline std::filesystem::path tool_path(const std::string& name) {
    return std::filesystem::path(INK_BINARY_DIR) / "bin" / name;
}

/// Runs `tool args` through the shell with `env` (e.g. "INK_LOG_LEVEL=warn") in front.
inline ToolResult run_tool(const std::filesystem::path& tool, const std::string& args,
                           const std::string& env = "") {
    const std::filesystem::path out = unique_temp("stdout");
    const std::filesystem::path err = unique_temp("stderr");
    const std::string cmd = (env.empty() ? "" : env + " ") + tool.string() + " " + args + " >" +
                            out.string() + " 2>" + err.string();
    const auto start = std::chrono::steady_clock::now();
    const int status = std::system(cmd.c_str());
    ToolResult r;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    auto slurp = [](const std::filesystem::path& p) {
        std::ifstream in(p, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    r.out = slurp(out);
    r.err = slurp(err);
    std::filesystem::remove(out);
    std::filesystem::remove(err);
    return r;
}

} // namespace ink::test
