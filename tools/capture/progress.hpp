#pragma once
// Progress on stderr: a redrawn one-line bar on a terminal (style, round, frame), one plain
// line per finished segment otherwise (logs, CI), so neither floods nor stays silent.

#include <chrono>
#include <cstdint>
#include <string>

namespace ink::capture {

/// Where a capture is.
struct ProgressState {
    std::string style;
    std::uint32_t round = 0; ///< 0-based
    std::uint32_t rounds = 0;
    const char* phase = "frame"; ///< "warm-up", "frame" (measured) or "drain"
    std::uint32_t frame = 0;     ///< frames of this phase done
    std::uint32_t frames = 0;    ///< frames of this phase in a segment
    std::uint64_t done = 0;      ///< frames done in the whole capture
    std::uint64_t total = 0;     ///< frames in the whole capture
};

/// Reports a capture's progress; terminal or plain mode is chosen from isatty(stderr).
class Progress {
  public:
    /// `tool` prefixes plain lines; `enabled` false prints nothing.
    Progress(std::string tool, bool enabled = true);
    /// After every frame: redraws the bar (at most 10 times a second) on a terminal.
    void frame(const ProgressState& state);
    /// After a segment: on a terminal the bar moves on; otherwise one line with its median.
    void segment_done(const ProgressState& state, double median_ms);
    /// Clears the bar (before an error line, or at the end).
    void finish();
    /// Whether stderr is a terminal.
    [[nodiscard]] bool terminal() const { return m_terminal; }

  private:
    void draw(const ProgressState& state);
    std::string m_tool;
    bool m_enabled;
    bool m_terminal;
    bool m_drawn = false;
    std::chrono::steady_clock::time_point m_last{};
};

} // namespace ink::capture
