#include <ink/core/check.hpp>
#include <ink/timing/clock.hpp>

#include <chrono>
#include <limits>

namespace ink::timing {

Clock::~Clock() = default;

std::int64_t SteadyClock::now_ns() const {
    static_assert(std::chrono::steady_clock::is_steady);
    const auto t = std::chrono::steady_clock::now().time_since_epoch();
    return std::chrono::duration_cast<std::chrono::duration<std::int64_t, std::nano>>(t).count();
}

ManualClock::ManualClock(std::int64_t start_ns) : m_now_ns(start_ns) {
    INK_CHECK(start_ns >= 0, "ManualClock must start at a non-negative time");
}

std::int64_t ManualClock::now_ns() const {
    return m_now_ns.load(std::memory_order_acquire);
}

void ManualClock::advance_ns(std::int64_t delta_ns) {
    INK_CHECK(delta_ns >= 0, "ManualClock::advance_ns: a monotonic clock cannot go backwards");
    const std::int64_t now = m_now_ns.load(std::memory_order_acquire);
    INK_CHECK(delta_ns <= std::numeric_limits<std::int64_t>::max() - now,
              "ManualClock::advance_ns: 64-bit nanosecond overflow");
    m_now_ns.fetch_add(delta_ns, std::memory_order_acq_rel);
}

void ManualClock::set_ns(std::int64_t t_ns) {
    INK_CHECK(t_ns >= m_now_ns.load(std::memory_order_acquire),
              "ManualClock::set_ns: a monotonic clock cannot go backwards");
    m_now_ns.store(t_ns, std::memory_order_release);
}

} // namespace ink::timing
