#pragma once
// Deferred destruction bookkeeping: items tagged with the frame serial that last may use them,
// destroyed once the GPU has completed that frame. Pure logic (no Vulkan), unit-tested alone.

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace ink::gpu {

/// A list of T waiting for frame serials to complete. Serials pushed must not decrease.
template <class T>
class RetireList {
  public:
    /// Queues `item` for destruction once frame `serial` has completed on the GPU.
    void push(std::uint64_t serial, T item) { m_items.push_back({serial, std::move(item)}); }

    /// Destroys (calls destroy(item) for) every item whose serial <= completed, oldest first.
    /// Returns how many were destroyed.
    template <class F>
    std::size_t collect(std::uint64_t completed, F&& destroy) {
        std::size_t n = 0;
        while (n < m_items.size() && m_items[n].serial <= completed) {
            destroy(m_items[n].item);
            ++n;
        }
        m_items.erase(m_items.begin(), m_items.begin() + static_cast<std::ptrdiff_t>(n));
        return n;
    }

    /// Destroys everything (after the device is idle).
    template <class F>
    std::size_t flush(F&& destroy) {
        return collect(UINT64_MAX, std::forward<F>(destroy));
    }

    [[nodiscard]] std::size_t size() const { return m_items.size(); }
    [[nodiscard]] bool empty() const { return m_items.empty(); }

  private:
    struct Entry {
        std::uint64_t serial;
        T item;
    };
    std::vector<Entry> m_items; // ordered by serial since pushes never go back in time
};

/// Tracks which frame serials have completed with N frames in flight, so a resource released
/// during frame S is destroyed only after the GPU finished every frame that may use it.
class FrameSerials {
  public:
    /// Starts a frame and returns its serial (1, 2, 3, ...).
    std::uint64_t begin() { return ++m_current; }
    /// Records that the frame with `serial` (and, on one queue, every earlier one) completed.
    void completed(std::uint64_t serial) {
        if (serial > m_completed) {
            m_completed = serial;
        }
    }
    /// Serial of the frame being recorded (0 before the first).
    [[nodiscard]] std::uint64_t current() const { return m_current; }
    /// Latest serial known to be complete.
    [[nodiscard]] std::uint64_t last_completed() const { return m_completed; }

  private:
    std::uint64_t m_current = 0;
    std::uint64_t m_completed = 0;
};

} // namespace ink::gpu
