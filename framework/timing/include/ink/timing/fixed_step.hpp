#pragma once
// FixedStep: the accumulator that turns variable frame times into whole fixed simulation steps
// (Gaffer on Games, "Fix Your Timestep!"); the scheduler's fixed_update stage runs advance()
// steps per frame and the renderer interpolates with alpha().

#include <cstdint>

namespace ink::timing {

/// A fixed-rate step accumulator in exact 64-bit nanoseconds, with a cap on steps per frame.
class FixedStep {
  public:
    /// Default simulation rate. Not 60: on a 60 Hz display the accumulator would sit on a step
    /// boundary and jitter would alternate 0 and 2 steps; 64 Hz leaves ~1 ms of slack per frame
    /// (always 1 or 2 steps for jitter up to +-1 ms) and 1/64 s is exact in binary (Bevy's choice).
    static constexpr double DEFAULT_HZ = 64.0;
    /// Default cap on steps per frame: 125 ms of simulation at 64 Hz.
    static constexpr int DEFAULT_MAX_STEPS = 8;

    /// Steps at `hz` (in [0.001, 1e9]; the step is 1e9 / hz rounded to whole ns), at most
    /// max_steps (>= 1) per advance().
    explicit FixedStep(double hz = DEFAULT_HZ, int max_steps = DEFAULT_MAX_STEPS);

    /// Adds a frame of frame_ns (>= 0) and returns how many steps to simulate now, at most
    /// max_steps(). Beyond the cap, whole steps of backlog are dropped (counted in dropped_ns())
    /// so a long pause cannot start a spiral of death; the fraction of a step is kept.
    int advance(std::int64_t frame_ns);
    /// Interpolation factor for rendering: leftover time / step, in [0, 1).
    [[nodiscard]] double alpha() const;
    /// The step in seconds (what a simulation step integrates over).
    [[nodiscard]] double step_seconds() const;
    /// The step in nanoseconds.
    [[nodiscard]] std::int64_t step_ns() const { return m_step_ns; }
    /// The rate actually stepped at: 1e9 / step_ns().
    [[nodiscard]] double hz() const;
    /// The cap on steps per advance().
    [[nodiscard]] int max_steps() const { return m_max_steps; }
    /// Time accumulated but not yet stepped (< step_ns()).
    [[nodiscard]] std::int64_t accumulator_ns() const { return m_run.accumulator_ns; }
    /// Steps returned by the last advance().
    [[nodiscard]] int last_steps() const { return m_run.last_steps; }
    /// Backlog the last advance() dropped because of the cap (0 if it was not capped).
    [[nodiscard]] std::int64_t last_dropped_ns() const { return m_run.last_dropped_ns; }
    /// Backlog dropped by every capped advance() so far.
    [[nodiscard]] std::int64_t dropped_ns() const { return m_run.dropped_ns; }
    /// How many advance() calls hit the cap.
    [[nodiscard]] std::uint64_t capped_frames() const { return m_run.capped_frames; }
    /// Steps returned by every advance() so far (simulated time = total_steps() * step_ns()).
    [[nodiscard]] std::uint64_t total_steps() const { return m_run.total_steps; }
    /// Empties the accumulator and the counters; the rate and cap stay.
    void reset() { m_run = {}; }

  private:
    // What reset() clears.
    struct Run {
        std::int64_t accumulator_ns = 0;
        int last_steps = 0;
        std::int64_t last_dropped_ns = 0;
        std::int64_t dropped_ns = 0;
        std::uint64_t capped_frames = 0;
        std::uint64_t total_steps = 0;
    };
    std::int64_t m_step_ns;
    int m_max_steps;
    Run m_run;
};

} // namespace ink::timing
