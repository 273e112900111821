#pragma once
// Input scripts: a text file of timed input events that drives a scripted run (docs/game.md).
// One event per line, `SECONDS ACTION [ARGS]`; `#` starts a comment. Actions: press KEY,
// release KEY (the movement keys W A S D Space Shift, held until released; the view keys 0-6 O H
// F1 and the panel's Up Down Left Right Tab, acting once when pressed), look DYAW DPITCH (degrees),
// quit; for window tests also resize W H, minimize, restore.

#include <ink/core/result.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace ink::game {

/// What a script line does.
enum class ScriptAction : std::uint8_t { Press, Release, Look, Quit, Resize, Minimize, Restore };

/// The keys a script can press: the movement keys first, then the view keys.
enum class ScriptKey : std::uint8_t {
    W,
    A,
    S,
    D,
    Space,
    Shift,
    Num0,
    Num1,
    Num2,
    Num3,
    Num4,
    Num5,
    Num6,
    O,
    H,
    F1,
    Up,
    Down,
    Left,
    Right,
    Tab
};
/// Number of movement keys (W .. Shift), the ones a step reads.
inline constexpr std::size_t MOVE_KEY_COUNT = 6;
/// Number of ScriptKey values.
inline constexpr std::size_t SCRIPT_KEY_COUNT = 21;

/// Whether a key is a view key (0-6, O, H, F1, the panel's arrows and Tab): it acts on press, in
/// the game, not the step.
constexpr bool is_view_key(ScriptKey key) {
    return static_cast<std::size_t>(key) >= MOVE_KEY_COUNT;
}

/// One parsed line.
struct ScriptEvent {
    double time = 0.0; ///< simulated seconds from the start of the run
    ScriptAction action = ScriptAction::Quit;
    ScriptKey key = ScriptKey::W; ///< press / release
    float a = 0.0f;               ///< look: yaw degrees (positive turns left); resize: width
    float b = 0.0f;               ///< look: pitch degrees (positive looks up); resize: height
    int line = 0;                 ///< 1-based line in the file
};

/// Parses a script; `name` prefixes errors ("walk.txt:3: unknown action 'jump' (...)"). Times
/// must be finite, >= 0 and never decrease.
Result<std::vector<ScriptEvent>> parse_input_script(std::string_view text, const std::string& name);
/// Reads and parses a script file (NotFound when it cannot be read).
Result<std::vector<ScriptEvent>> load_input_script(const std::filesystem::path& path);

/// The name scripts use for a key ("Space").
std::string_view script_key_name(ScriptKey key);

} // namespace ink::game
