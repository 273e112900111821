#pragma once
// inkwell-render as a library: the whole tool behind main(), so a test can run exactly what the
// binary runs with extra plugins (a test-only style) added to the App.

#include <ink/app/app.hpp>

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <string>

namespace ink::render_tool {

/// The tool's name in messages.
inline constexpr const char* TOOL = "inkwell-render";

/// The command line.
struct Options {
    std::string scene;
    std::string mesh;
    std::string style = "plain";
    bool style_given = false;
    int shades = 4;
    bool shades_given = false;
    std::string outline = "none";
    std::uint32_t width = 1280;
    std::uint32_t height = 720;
    bool hud = false;
    std::string out = "inkwell.png";
    bool validate = false;
    std::string device;
    float falloff_k = 10000.0f;
};

/// Adds the tool's options to `cli`; `styles` lists the style names for --help.
void add_options(CLI::App& cli, Options& opt, const std::string& styles);
/// Call after parsing: records which options were given.
void finish_options(const CLI::App& cli, Options& opt);

/// Renders one frame as the tool does and writes the image; `plugins` adds the styles (and
/// passes) to the App before the scene loads. Returns the exit code (0, 1 or 2; messages on
/// stderr, the written path on stdout).
int run(const Options& opt, const std::function<void(app::App&)>& plugins);

} // namespace ink::render_tool
