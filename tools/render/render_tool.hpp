#pragma once
// inkwell-render as a library: the whole tool behind main(), so a test can run exactly what the
// binary runs with extra plugins (a test-only style) added to the App.

#include <ink/app/app.hpp>

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace ink::render_tool {

/// The tool's name in messages.
inline constexpr const char* TOOL = "inkwell-render";

/// --distance, --fov, --azimuth, --elevation: an orbit camera around the scene's bounds; what is
/// not given takes the default view's value (the one a scene without a camera gets).
struct OrbitCamera {
    std::optional<float> distance;  ///< from the bounds' centre; default: the bounds fit the view
    std::optional<float> fov;       ///< vertical field of view, degrees (default 45.8, 0.8 rad)
    std::optional<float> azimuth;   ///< degrees about +Y; 0 looks from +Z, 90 from +X (26.6)
    std::optional<float> elevation; ///< degrees above the horizon (21.9)
    /// Whether any of them was given.
    [[nodiscard]] bool given() const { return distance || fov || azimuth || elevation; }
};

/// Places an active orbit camera (and switches the other cameras off); returns its entity. The
/// world's transforms must be current (after App::prepare).
ecs::Entity place_orbit_camera(app::App& app, const OrbitCamera& camera);

/// The command line.
struct Options {
    std::string scene;
    std::string mesh;
    std::string style = "plain";
    bool style_given = false;
    int shades = 4;
    bool shades_given = false;
    std::string tam;          ///< --tam NAME|DIR ("" when not given)
    std::string hatch_blend;  ///< --hatch-blend table1|two-tone|six-way ("" when not given)
    std::string hatch_coords; ///< --hatch-coords uv|object|screen ("" when not given)
    double hatch_scale = 4.0;
    bool hatch_scale_given = false;
    std::string outline = "none";
    bool outline_given = false;
    float outline_width = 2.0f;
    bool outline_width_given = false;
    std::string outline_color = "000000";
    bool outline_color_given = false;
    std::string edges = "depth-normal";
    OrbitCamera camera; ///< filled by finish_options from the four values below
    float distance = 0.0f;
    float fov = 0.0f;
    float azimuth = 0.0f;
    float elevation = 0.0f;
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
