#pragma once
// inkwell-game's runs: in a window (real time, or scripted), headless (offscreen, scripted or
// for N frames) or without rendering at all (the simulation alone, for tests). See
// docs/game.md.

#include "controller.hpp"
#include "input_script.hpp"
#include "level_geometry.hpp"

#include <ink/assets/model.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ink::game {

/// The command line, parsed.
struct GameOptions {
    std::string level;        ///< glTF level; "" = the sample courtyard
    std::string input;        ///< input script; "" = the keyboard and mouse (window only)
    std::string trace;        ///< trace CSV; "" = none
    bool headless = false;    ///< offscreen target instead of a window
    bool no_render = false;   ///< simulation only: no window, no GPU
    std::uint64_t frames = 0; ///< stop after this many frames; 0 = at the script's end
    bool validate = false;    ///< Vulkan validation layer; any message fails the run (exit 1)
    std::uint32_t width = 1280;
    std::uint32_t height = 720;
    std::string device;     ///< "", "cpu", "gpu" or part of a device name
    std::string screenshot; ///< headless: write the last frame here (PNG); "" = none
    bool hud = true;        ///< start with the HUD shown (H toggles it)
};

/// What a run needs from its files, loaded and checked before anything starts.
struct GameInputs {
    std::string level_path;
    assets::Model model;
    LevelGeometry geometry;
    std::optional<std::vector<ScriptEvent>> script;
};

/// The sample level (assets/levels/courtyard.gltf under the asset folder).
std::string default_level();

/// Loads the level, its collision geometry and spawn point, and the script; the error is the
/// one line to print (exit 2 for bad or unreadable input).
Result<GameInputs> load_inputs(const GameOptions& options);

/// The controller the game plays with.
ControllerSettings player_settings();

/// --no-render: the simulation alone, one fixed step per frame. Returns the exit code.
int run_simulation_only(const GameOptions& options, GameInputs& inputs);
/// A window or an offscreen target, with the App. Returns the exit code.
int run_with_app(const GameOptions& options, GameInputs& inputs);

} // namespace ink::game
