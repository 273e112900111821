#include "progress.hpp"

#include <algorithm>
#include <cstdio>
#include <unistd.h>

namespace ink::capture {

Progress::Progress(std::string tool, bool enabled)
    : m_tool(std::move(tool)), m_enabled(enabled), m_terminal(::isatty(STDERR_FILENO) == 1) {}

void Progress::draw(const ProgressState& s) {
    constexpr int WIDTH = 28;
    const double f = s.total > 0 ? static_cast<double>(s.done) / static_cast<double>(s.total) : 0.0;
    const int filled = std::clamp(static_cast<int>(f * WIDTH + 0.5), 0, WIDTH);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(WIDTH - filled), '.');
    // \r + erase-to-end redraws in place; the line stays shorter than 80 columns.
    std::fprintf(stderr, "\r%s [%s] %3d%%  round %u/%u  %-12s %s %u/%u\x1b[K", m_tool.c_str(),
                 bar.c_str(), static_cast<int>(f * 100.0), s.round + 1, s.rounds, s.style.c_str(),
                 s.phase, s.frame, s.frames);
    std::fflush(stderr);
    m_drawn = true;
}

void Progress::frame(const ProgressState& state) {
    if (!m_enabled || !m_terminal) {
        return;
    }
    const auto now = std::chrono::steady_clock::now();
    if (m_drawn && now - m_last < std::chrono::milliseconds(100)) {
        return;
    }
    m_last = now;
    draw(state);
}

void Progress::segment_done(const ProgressState& state, double median_ms) {
    if (!m_enabled) {
        return;
    }
    if (m_terminal) {
        draw(state);
        return;
    }
    std::fprintf(stderr, "%s: round %u/%u %s: %u frames, median %.3f ms\n", m_tool.c_str(),
                 state.round + 1, state.rounds, state.style.c_str(), state.frames, median_ms);
    std::fflush(stderr);
}

void Progress::finish() {
    if (m_enabled && m_terminal && m_drawn) {
        std::fprintf(stderr, "\r\x1b[K");
        std::fflush(stderr);
        m_drawn = false;
    }
}

} // namespace ink::capture
