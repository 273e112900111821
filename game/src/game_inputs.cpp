// Loading a run's files and the --no-render loop: everything of the game that needs no GPU.
#include "game.hpp"
#include "simulation.hpp"

#include <ink/assets/gltf_loader.hpp>
#include <ink/core/paths.hpp>
#include <ink/timing/fixed_step.hpp>
#include <ink/tools/cli.hpp>

#include <cstdio>

namespace ink::game {
namespace {

constexpr const char* TOOL = "inkwell-game";

} // namespace

std::string default_level() {
    return (asset_dir() / "levels" / "courtyard.gltf").string();
}

ControllerSettings player_settings() {
    return ControllerSettings{};
}

Result<GameInputs> load_inputs(const GameOptions& options) {
    GameInputs in;
    if (!options.input.empty()) {
        auto script = load_input_script(options.input);
        if (!script) {
            return script.error();
        }
        in.script = std::move(*script);
    }
    in.level_path = options.level.empty() ? default_level() : options.level;
    auto model = assets::load_gltf(in.level_path);
    if (!model) {
        return model.error();
    }
    in.model = std::move(*model);
    auto geometry =
        level_geometry(in.model, std::filesystem::path(in.level_path).filename().string());
    if (!geometry) {
        return geometry.error();
    }
    in.geometry = std::move(*geometry);
    return in;
}

int run_simulation_only(const GameOptions& options, GameInputs& inputs) {
    // The fixed step is the App's (64 Hz, docs/timing.md), so a --no-render trace is the
    // trace of the same script with rendering.
    const timing::FixedStep fixed(timing::FixedStep::DEFAULT_HZ);
    Simulation sim(inputs.geometry, player_settings(), fixed.step_seconds());
    if (inputs.script) {
        sim.set_script(*inputs.script);
    }
    if (!options.trace.empty()) {
        auto trace = TraceWriter::open(options.trace);
        if (!trace) {
            return tools::fail(TOOL, trace.error().message, trace.error().exit_code());
        }
        sim.set_trace(std::move(*trace));
    }
    for (std::uint64_t frame = 0; options.frames == 0 || frame < options.frames; ++frame) {
        if (sim.script_finished()) {
            break;
        }
        (void)sim.apply_due_events(); // window events mean nothing without a window
        sim.step();
    }
    if (auto done = sim.finish(); !done) {
        return tools::fail(TOOL, done.error().message, done.error().exit_code());
    }
    return 0;
}

} // namespace ink::game
