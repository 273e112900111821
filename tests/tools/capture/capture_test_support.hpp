#pragma once
// Helpers shared by the inkwell-capture tests: run the binary, read its files.
#include <ink/render/style_library.hpp>
#include <ink/styles/builtin.hpp>
#include <ink/test/rgba_image.hpp>
#include <ink/test/tool_process.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace ink::capture_test {

namespace fs = std::filesystem;

inline const fs::path TOOL = test::tool_path("inkwell-capture");

/// A fresh, empty folder under the temp directory, unique to this process (ctest runs every
/// test in a process of its own, possibly in parallel).
inline fs::path fresh_dir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() /
                         ("inkwell-capture-test-" + std::to_string(::getpid()) + "-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

/// Runs the tool with `args` (and `env` in front); stdout and stderr go to separate strings.
/// Returns the exit code.
inline int run_tool(const std::string& args, std::string* out = nullptr, std::string* err = nullptr,
                    const std::string& env = "") {
    const test::ToolResult r = test::run_tool(TOOL, args, env);
    if (out != nullptr) {
        *out = r.out;
    }
    if (err != nullptr) {
        *err = r.err;
    }
    return r.code;
}

/// The whole file as bytes.
inline std::string read_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// An 8-bit RGBA image read with OpenImageIO (empty when unreadable).
using Image = test::RgbaImage;

inline Image load_png(const fs::path& path) {
    return test::load_rgba(path);
}

/// Three registered styles including plain (fewer if fewer are registered).
inline std::vector<std::string> three_styles() {
    render::StyleLibrary library;
    (void)styles::add_builtin_styles(library);
    std::vector<std::string> names = library.names();
    std::vector<std::string> out = {"plain"};
    for (const std::string& n : names) {
        if (n != "plain" && out.size() < 3) {
            out.push_back(n);
        }
    }
    return out;
}

/// Names joined with commas.
inline std::string comma_list(const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) {
        s += (s.empty() ? "" : ",") + n;
    }
    return s;
}

/// Whether the tool's stderr says there is no usable Vulkan device (the test then skips).
inline bool no_device(const std::string& err) {
    return err.find("Vulkan") != std::string::npos && (err.find("no usable") != std::string::npos ||
                                                       err.find("no Vulkan") != std::string::npos);
}

/// Non-empty lines of text.
inline std::size_t line_count(const std::string& text) {
    std::size_t n = 0;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        n += line.empty() ? 0 : 1;
    }
    return n;
}

/// Files in a folder (names), hidden ones included.
inline std::vector<std::string> list_dir(const fs::path& dir) {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

} // namespace ink::capture_test
