#include <ink/core/check.hpp>
#include <ink/timing/fixed_step.hpp>

#include <cmath>
#include <limits>

namespace ink::timing {

FixedStep::FixedStep(double hz, int max_steps) : m_step_ns(0), m_max_steps(max_steps) {
    INK_CHECK(std::isfinite(hz) && hz >= 1e-3 && hz <= 1e9,
              "FixedStep: rate must be in [0.001, 1e9] Hz");
    INK_CHECK(max_steps >= 1, "FixedStep: max_steps must be at least 1");
    m_step_ns = std::llround(1e9 / hz);
}

int FixedStep::advance(std::int64_t frame_ns) {
    INK_CHECK(frame_ns >= 0, "FixedStep::advance: negative frame time");
    INK_CHECK(frame_ns <= std::numeric_limits<std::int64_t>::max() - m_run.accumulator_ns,
              "FixedStep::advance: 64-bit nanosecond overflow");
    m_run.accumulator_ns += frame_ns;
    const std::int64_t due = m_run.accumulator_ns / m_step_ns;
    const std::int64_t steps = due < m_max_steps ? due : m_max_steps;
    m_run.accumulator_ns -= due * m_step_ns; // keep only the fraction of a step
    m_run.last_dropped_ns = (due - steps) * m_step_ns;
    if (due > steps) {
        m_run.dropped_ns += m_run.last_dropped_ns;
        ++m_run.capped_frames;
    }
    m_run.last_steps = static_cast<int>(steps);
    m_run.total_steps += static_cast<std::uint64_t>(steps);
    return m_run.last_steps;
}

double FixedStep::alpha() const {
    return static_cast<double>(m_run.accumulator_ns) / static_cast<double>(m_step_ns);
}

double FixedStep::step_seconds() const {
    return static_cast<double>(m_step_ns) / 1e9;
}

double FixedStep::hz() const {
    return 1e9 / static_cast<double>(m_step_ns);
}

} // namespace ink::timing
