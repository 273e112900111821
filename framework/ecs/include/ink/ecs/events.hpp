#pragma once
// Typed per-frame event queues. An event sent during frame N is in read() for the rest of
// frame N; at frame end (World::update_events, called by Schedule::run_frame) it moves to
// previous() for frame N+1 and is dropped after that. A cursor reads each event exactly once
// across that window, so a system running before the sender in the frame still sees it.

#include <algorithm>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace ink::ecs {

/// Type-erased part of Events<E> the world needs at frame end.
class EventsBase {
  public:
    virtual ~EventsBase() = default;
    /// Frame end: this frame's events become previous(), the last frame's are dropped.
    virtual void update() = 0;
};

/// A reader's position in an event stream (one per reading system).
struct EventCursor {
    std::uint64_t next = 0; ///< sequence number of the first unread event
};

/// The queue of events of type E.
template <class E>
class Events final : public EventsBase {
  public:
    /// Queues an event for this frame.
    void send(E event) { m_current.push_back(std::move(event)); }
    /// Queues an event built in place.
    template <class... A>
    E& emplace(A&&... args) {
        return m_current.emplace_back(std::forward<A>(args)...);
    }
    /// Events sent so far this frame, in send order.
    [[nodiscard]] std::span<const E> read() const { return m_current; }
    /// Events sent during the previous frame.
    [[nodiscard]] std::span<const E> previous() const { return m_previous; }
    /// Number of events sent this frame.
    [[nodiscard]] std::size_t size() const { return m_current.size(); }
    /// Whether no event was sent this frame.
    [[nodiscard]] bool empty() const { return m_current.empty(); }

    /// Calls f(const E&) for every event of the previous and current frames the cursor has not
    /// seen, oldest first, and advances the cursor. Returns how many were read.
    template <class F>
    std::size_t read(EventCursor& cursor, F&& f) const {
        std::size_t count = 0;
        const std::uint64_t first = std::max(cursor.next, m_previous_start);
        for (std::uint64_t i = first; i < m_current_start; ++i) {
            f(m_previous[static_cast<std::size_t>(i - m_previous_start)]);
            ++count;
        }
        const std::uint64_t end = m_current_start + m_current.size();
        for (std::uint64_t i = std::max(first, m_current_start); i < end; ++i) {
            f(m_current[static_cast<std::size_t>(i - m_current_start)]);
            ++count;
        }
        cursor.next = end;
        return count;
    }

    void update() override {
        std::swap(m_previous, m_current);
        m_current.clear();
        m_previous_start = m_current_start;
        m_current_start += m_previous.size();
    }

    /// Drops every queued event (both frames); cursors stay consistent.
    void clear() {
        m_previous_start = m_current_start + m_current.size();
        m_current_start = m_previous_start;
        m_previous.clear();
        m_current.clear();
    }

  private:
    std::vector<E> m_previous;
    std::vector<E> m_current;
    std::uint64_t m_previous_start = 0; ///< sequence number of m_previous[0]
    std::uint64_t m_current_start = 0;  ///< sequence number of m_current[0]
};

} // namespace ink::ecs
