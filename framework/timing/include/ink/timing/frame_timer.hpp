#pragma once
// FrameTimer: measures frames with a Clock and feeds FrameStats.

#include <ink/timing/clock.hpp>
#include <ink/timing/frame_stats.hpp>

#include <cstddef>
#include <cstdint>

namespace ink::timing {

/// Measures frame times. Frames tile the timeline: each frame starts where the previous one
/// ended (the first starts at its begin_frame()), so time spent between end_frame() and the
/// next begin_frame() - vsync, a minimised window, a breakpoint - belongs to the next frame
/// and the frame times sum to the wall-clock span. That is what makes FrameStats' FPS
/// (frames / elapsed) the real frame rate. Nothing is ever excluded: a pause shows as a long
/// frame.
class FrameTimer {
  public:
    /// Reads `clock`, which must outlive the timer; stats keep `window` frames and budget_ms.
    explicit FrameTimer(const Clock& clock, std::size_t window = DEFAULT_WINDOW,
                        double budget_ms = DEFAULT_BUDGET_MS);

    /// Starts a frame; must not already be in one.
    void begin_frame();
    /// Ends the frame begun last, adds its duration to stats() and returns it in ns.
    std::int64_t end_frame();

    /// Whether begin_frame() was called without its end_frame().
    [[nodiscard]] bool in_frame() const { return m_in_frame; }
    /// Frames ended so far.
    [[nodiscard]] std::uint64_t frames() const { return m_stats.frame_count(); }
    /// Duration of the last ended frame; 0 before the first.
    [[nodiscard]] std::int64_t last_ns() const { return m_stats.last_ns(); }
    /// Time from the last begin_frame() to its end_frame() (the frame's own work, excluding
    /// the gap before it); 0 before the first frame.
    [[nodiscard]] std::int64_t last_busy_ns() const { return m_last_busy_ns; }
    /// Clock time at which the last ended frame ended; 0 before the first.
    [[nodiscard]] std::int64_t last_end_ns() const { return m_last_end_ns; }
    /// The statistics fed by end_frame().
    [[nodiscard]] const FrameStats& stats() const { return m_stats; }
    /// The statistics, for reset().
    [[nodiscard]] FrameStats& stats() { return m_stats; }

  private:
    const Clock* m_clock;
    FrameStats m_stats;
    std::int64_t m_frame_start_ns = 0; // where the current frame's interval starts
    std::int64_t m_begin_ns = 0;       // the current frame's begin_frame() time
    std::int64_t m_last_end_ns = 0;
    std::int64_t m_last_busy_ns = 0;
    bool m_in_frame = false;
    bool m_started = false; // a frame has ended, so the next one starts at m_last_end_ns
};

} // namespace ink::timing
