#pragma once
// Time sources. Everything in the framework that needs the time asks a Clock, so tests and
// captures can inject a ManualClock; SteadyClock is the only place that reads the system time.

#include <atomic>
#include <cstdint>

namespace ink::timing {

/// A monotonic time source in 64-bit nanoseconds (292 years of range); never goes backwards.
class Clock {
  public:
    virtual ~Clock();
    /// Current time in nanoseconds since an unspecified, fixed origin.
    [[nodiscard]] virtual std::int64_t now_ns() const = 0;

  protected:
    /// Only implementations construct, copy and assign (no slicing through the interface).
    Clock() = default;
    Clock(const Clock&) = default;
    Clock& operator=(const Clock&) = default;
};

/// The system's monotonic clock (std::chrono::steady_clock); unaffected by wall-clock changes.
class SteadyClock final : public Clock {
  public:
    /// Nanoseconds since the steady clock's origin (usually boot).
    [[nodiscard]] std::int64_t now_ns() const override;
};

/// A clock that moves only when told to, for tests and deterministic captures. now_ns() may be
/// read from any thread while one thread moves it.
class ManualClock final : public Clock {
  public:
    /// Starts at start_ns (must be >= 0).
    explicit ManualClock(std::int64_t start_ns = 0);

    /// The time last set.
    [[nodiscard]] std::int64_t now_ns() const override;
    /// Moves the clock forward by delta_ns (>= 0; a negative step aborts: clocks are monotonic).
    void advance_ns(std::int64_t delta_ns);
    /// Sets the clock to t_ns, which must not be earlier than now_ns().
    void set_ns(std::int64_t t_ns);

  private:
    std::atomic<std::int64_t> m_now_ns;
};

} // namespace ink::timing
