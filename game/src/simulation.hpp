#pragma once
// The simulation of one run, without any window or GPU: the level's collision world, the
// player's controller, the keys held, an optional input script played against simulated time
// and an optional trace. The game calls step() once per fixed step (exactly once per frame in
// scripted runs, so a run is the same on any machine); --no-render runs only this.

#include "collision_world.hpp"
#include "controller.hpp"
#include "input_script.hpp"
#include "level_geometry.hpp"
#include "trace.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace ink::game {

/// The movement keys held down.
struct HeldKeys {
    std::array<bool, MOVE_KEY_COUNT> down{};

    [[nodiscard]] bool is_down(ScriptKey k) const { return down[static_cast<std::size_t>(k)]; }
    /// The intent these keys express (W/S forward and back, A/D left and right, Shift runs,
    /// Space jumps).
    [[nodiscard]] MoveIntent intent() const;
};

/// One run's simulation.
class Simulation {
  public:
    /// A player at the level's spawn point; `step_seconds` is the fixed step.
    Simulation(const LevelGeometry& level, const ControllerSettings& settings, double step_seconds);

    /// Plays `events` from now on: each step first applies the events due at its start time.
    void set_script(std::vector<ScriptEvent> events);
    /// Writes a trace row after every step.
    void set_trace(std::unique_ptr<TraceWriter> trace) { m_trace = std::move(trace); }

    /// Applies the script events due at the start of the next step (movement keys, look,
    /// quit) and returns the others for the caller: window events (resize, minimize, restore)
    /// and view key presses (0-6, O, H, F1, Up, Down, Left, Right, Tab; their releases are
    /// dropped). Does nothing without a script.
    std::vector<ScriptEvent> apply_due_events();
    /// One fixed step with the keys held now.
    void step();

    /// Whether the run has reached its end: the script's quit, or past its last event when it
    /// has no quit (false without a script).
    [[nodiscard]] bool script_finished() const;
    [[nodiscard]] bool scripted() const { return m_scripted; }
    /// Simulated seconds so far (steps x step).
    [[nodiscard]] double time() const;
    [[nodiscard]] std::uint64_t steps() const { return m_steps; }
    [[nodiscard]] double step_seconds() const { return m_step; }

    [[nodiscard]] HeldKeys& keys() { return m_keys; }
    [[nodiscard]] CharacterController& player() { return *m_player; }
    [[nodiscard]] const CollisionWorld& world() const { return *m_world; }
    /// Closes the trace (an error when writing it failed).
    Result<void> finish();

  private:
    std::unique_ptr<CollisionWorld> m_world;
    std::unique_ptr<CharacterController> m_player;
    std::unique_ptr<TraceWriter> m_trace;
    std::vector<ScriptEvent> m_events;
    std::size_t m_next = 0;
    std::optional<double> m_quit_at;
    bool m_scripted = false;
    HeldKeys m_keys;
    double m_step;
    std::uint64_t m_steps = 0;
};

} // namespace ink::game
