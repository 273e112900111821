// inkwell-game: a first-person walk through the sample courtyard (docs/game.md).
#include "game.hpp"

#include <ink/core/log.hpp>
#include <ink/tools/cli.hpp>
#include <ink/tools/image_file.hpp>

#include <cstdlib>
#include <string>

namespace {

constexpr const char* TOOL = "inkwell-game";

} // namespace

int main(int argc, char** argv) {
    ink::game::GameOptions opt;
    CLI::App cli{"A first-person walk through a hand-drawn courtyard. WASD + mouse to walk and "
                 "look, Space jumps, Shift runs, 1-6 and 0 switch styles, O outlines, H the HUD, "
                 "Esc frees the cursor (twice quits). Scripted runs (--input) advance exactly one "
                 "fixed step per frame.",
                 TOOL};
    cli.add_option("--level", opt.level,
                   "level: glTF 2.0 with a spawn node (default: " + ink::game::default_level() +
                       ")");
    cli.add_option("--input", opt.input,
                   "input script: lines 'SECONDS press|release KEY', 'SECONDS look DYAW DPITCH', "
                   "'SECONDS quit' (docs/game.md)");
    cli.add_option("--trace", opt.trace, "write t,x,y,z,yaw,pitch,grounded per fixed step (CSV)");
    auto* headless = cli.add_flag("--headless", opt.headless, "render offscreen, no window");
    auto* no_render =
        cli.add_flag("--no-render", opt.no_render, "simulate only: no window, no GPU");
    headless->excludes(no_render);
    cli.add_option("--frames", opt.frames, "stop after N frames (default: at the script's end)")
        ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 40));
    ink::tools::add_validate_flag(cli, opt.validate);
    ink::tools::add_size_options(cli, opt.width, opt.height, "window (or offscreen image)");
    ink::tools::add_device_option(cli, opt.device);
    cli.add_option("--screenshot", opt.screenshot,
                   "with --headless: write the last frame to this PNG");
    bool no_hud = false;
    cli.add_flag("--no-hud", no_hud, "start with the HUD hidden (H shows it)");
    if (auto code = ink::tools::parse_cli(cli, argc, argv)) {
        return *code;
    }
    opt.hud = !no_hud;
    if ((opt.headless || opt.no_render) && opt.input.empty() && opt.frames == 0) {
        return ink::tools::fail(TOOL, std::string(opt.headless ? "--headless" : "--no-render") +
                                          " needs --input SCRIPT or --frames N (it would never "
                                          "end)");
    }
    if (!opt.screenshot.empty()) {
        if (!opt.headless) {
            return ink::tools::fail(TOOL, "--screenshot needs --headless");
        }
        if (auto w = ink::tools::check_writable(opt.screenshot); !w) {
            return ink::tools::fail(TOOL, w.error().message);
        }
    }
    if (std::getenv("INK_LOG_LEVEL") == nullptr && (opt.no_render || !opt.input.empty())) {
        // Scripted runs report through their exit code and trace; warnings still show.
        ink::log::set_level(ink::log::Level::Warn);
    }
    auto inputs = ink::game::load_inputs(opt);
    if (!inputs) {
        return ink::tools::fail(TOOL, inputs.error().message, inputs.error().exit_code());
    }
    if (opt.no_render) {
        return ink::game::run_simulation_only(opt, *inputs);
    }
    return ink::game::run_with_app(opt, *inputs);
}
