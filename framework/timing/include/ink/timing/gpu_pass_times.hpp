#pragma once
// GpuPassTimes: per-render-pass GPU times from raw Vulkan timestamp ticks. The Vulkan side
// (query pools, vkCmdWriteTimestamp, vkGetQueryPoolResults) lives in framework/gpu and feeds
// this class plain integers; nothing here includes Vulkan headers.

#include <ink/timing/frame_stats.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ink::timing {

/// Whether GPU pass times can be shown.
enum class GpuTimingState {
    Unsupported, ///< the device or queue has no timestamps: report "unavailable", never zeros
    Pending,     ///< supported, but no frame's results have been recorded yet
    Available,   ///< at least one frame recorded
};

/// Name of a state for logs, HUD and JSON: "unsupported", "pending" or "available".
[[nodiscard]] std::string_view to_string(GpuTimingState state);

/// Per-pass GPU time statistics (one FrameStats per pass: the same rolling window as CPU
/// frames). Frames in flight: frame N writes its timestamps into slot N % frames_in_flight;
/// when the CPU reuses that slot for frame N + frames_in_flight its fence has signalled, so
/// begin_frame() hands back N and the results are read without stalling - a latency of
/// frames_in_flight frames (N-2 with two frames in flight).
class GpuPassTimes {
  public:
    /// `pass_names` (unique, at least one) in the order of record()'s tick pairs;
    /// timestamp_period_ns is VkPhysicalDeviceLimits::timestampPeriod; valid_bits is the
    /// queue family's timestampValidBits (0 means no timestamps); `supported` is false when
    /// the device cannot time at all (timestampComputeAndGraphics false, no query pool).
    GpuPassTimes(std::vector<std::string> pass_names, double timestamp_period_ns,
                 std::uint32_t valid_bits, bool supported, std::size_t window = DEFAULT_WINDOW,
                 std::uint32_t frames_in_flight = 2);

    /// Call when starting to record frame `frame_index` (strictly increasing), after waiting
    /// for its slot's fence. Returns the earlier frame whose queries that slot holds and whose
    /// results should be read now (frame_index - frames_in_flight in steady state), or nullopt
    /// while the slot is unused or when timestamps are unsupported. A frame index that skips
    /// (frames submitted without a begin_frame() here) can leave a slot holding a frame older
    /// than one already recorded: that frame is counted unavailable and not handed back.
    std::optional<std::uint64_t> begin_frame(std::uint64_t frame_index);
    /// The query-pool slot frame `frame_index` uses.
    [[nodiscard]] std::size_t slot(std::uint64_t frame_index) const;

    /// Records frame `frame_index`'s raw timestamps: a begin and an end tick per pass, in
    /// pass_names() order. Ticks are masked to valid_bits (the difference taken modulo
    /// 2^valid_bits, so a counter wrap inside a pass is fine) and converted with the period.
    /// Frame indices strictly increase across record() and record_unavailable(). A pass whose
    /// difference converts to more than an hour is treated as garbage: the whole frame is
    /// counted as unavailable instead.
    void record(std::uint64_t frame_index, std::span<const std::uint64_t> begin_end_ticks);
    /// Records that frame `frame_index`'s results could not be read (not ready, query reset).
    void record_unavailable(std::uint64_t frame_index);

    /// Whether the device can time passes at all.
    [[nodiscard]] bool supported() const { return m_supported; }
    /// Whether there are numbers to show (state() == Available).
    [[nodiscard]] bool available() const { return state() == GpuTimingState::Available; }
    /// Unsupported, Pending or Available.
    [[nodiscard]] GpuTimingState state() const;

    /// Rolling-window figures for a pass, or nullopt when unavailable. The name must exist.
    [[nodiscard]] std::optional<FrameSummary> pass(std::string_view name) const;
    /// Whole-run figures for a pass, or nullopt when unavailable. The name must exist.
    [[nodiscard]] std::optional<FrameSummary> pass_total(std::string_view name) const;
    /// A pass's time in the last recorded frame (last_frame()); NaN when unavailable, never 0.
    [[nodiscard]] double last_ms(std::string_view name) const;
    /// Sum over passes of last_ms(); NaN when unavailable.
    [[nodiscard]] double last_sum_ms() const;
    /// The pass's statistics; the name must exist. Empty while unavailable.
    [[nodiscard]] const FrameStats& stats(std::string_view name) const;
    /// Whether a pass of that name exists.
    [[nodiscard]] bool has_pass(std::string_view name) const;

    /// The frame last_ms() reports, or nullopt before the first record().
    [[nodiscard]] std::optional<std::uint64_t> last_frame() const { return m_last_frame; }
    /// Newest begun frame minus last recorded frame (frames_in_flight in steady state), or
    /// nullopt until both exist.
    [[nodiscard]] std::optional<std::uint64_t> latency_frames() const;
    /// Frames recorded with times.
    [[nodiscard]] std::uint64_t frames_recorded() const { return m_frames_recorded; }
    /// Frames recorded as unavailable.
    [[nodiscard]] std::uint64_t frames_unavailable() const { return m_frames_unavailable; }

    /// Pass names in tick order.
    [[nodiscard]] const std::vector<std::string>& pass_names() const { return m_names; }
    /// Nanoseconds per tick.
    [[nodiscard]] double timestamp_period_ns() const { return m_period_ns; }
    /// Meaningful bits per timestamp (0 when unsupported).
    [[nodiscard]] std::uint32_t valid_bits() const { return m_valid_bits; }
    /// The mask applied to ticks: the low valid_bits() bits.
    [[nodiscard]] std::uint64_t tick_mask() const { return m_mask; }
    /// Query-pool slots (frames in flight).
    [[nodiscard]] std::uint32_t frames_in_flight() const { return m_frames_in_flight; }

    /// (end - begin) mod (mask + 1) in ns (ticks times period_ns, not rounded); both ticks are
    /// masked first. mask must be 2^k - 1 with k >= 1.
    [[nodiscard]] static double ticks_to_ns(std::uint64_t begin, std::uint64_t end,
                                            std::uint64_t mask, double period_ns);

  private:
    [[nodiscard]] std::size_t index_of(std::string_view name) const;
    void advance_frame(std::uint64_t frame_index);

    std::vector<std::string> m_names;
    std::vector<FrameStats> m_stats;
    std::vector<double> m_last_ms;
    std::vector<std::int64_t> m_scratch_ns;            // record()'s conversions; sized once
    std::vector<std::optional<std::uint64_t>> m_slots; // frame whose queries each slot holds
    double m_period_ns;
    std::uint32_t m_valid_bits;
    std::uint64_t m_mask;
    std::uint32_t m_frames_in_flight;
    bool m_supported;
    std::optional<std::uint64_t> m_last_frame;    // last frame with times
    std::optional<std::uint64_t> m_last_resolved; // last frame recorded either way
    std::optional<std::uint64_t> m_newest_begun;
    std::uint64_t m_frames_recorded = 0;
    std::uint64_t m_frames_unavailable = 0;
    bool m_warned_garbage = false;
};

} // namespace ink::timing
