#include <ink/core/check.hpp>
#include <ink/timing/frame_timer.hpp>

namespace ink::timing {

FrameTimer::FrameTimer(const Clock& clock, std::size_t window, double budget_ms)
    : m_clock(&clock), m_stats(window, budget_ms) {}

void FrameTimer::begin_frame() {
    INK_CHECK(!m_in_frame, "FrameTimer::begin_frame: previous frame not ended");
    m_begin_ns = m_clock->now_ns();
    m_frame_start_ns = m_started ? m_last_end_ns : m_begin_ns;
    m_in_frame = true;
}

std::int64_t FrameTimer::end_frame() {
    INK_CHECK(m_in_frame, "FrameTimer::end_frame: no frame begun");
    const std::int64_t now = m_clock->now_ns();
    INK_CHECK(now >= m_begin_ns, "FrameTimer::end_frame: the clock went backwards");
    const std::int64_t duration = now - m_frame_start_ns;
    m_stats.add_frame_ns(duration);
    m_last_busy_ns = now - m_begin_ns;
    m_last_end_ns = now;
    m_started = true;
    m_in_frame = false;
    return duration;
}

} // namespace ink::timing
