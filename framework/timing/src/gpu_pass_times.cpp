#include <ink/core/check.hpp>
#include <ink/core/log.hpp>
#include <ink/timing/gpu_pass_times.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace ink::timing {

namespace {

// A single pass longer than this is not a measurement (drivers reset the device long before):
// it is an unwritten or reset query read as garbage.
constexpr double MAX_PASS_NS = 3600.0 * 1e9;

std::uint64_t mask_of(std::uint32_t bits) {
    return bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
}

} // namespace

std::string_view to_string(GpuTimingState state) {
    switch (state) {
    case GpuTimingState::Unsupported:
        return "unsupported";
    case GpuTimingState::Pending:
        return "pending";
    case GpuTimingState::Available:
        return "available";
    }
    return "unknown";
}

GpuPassTimes::GpuPassTimes(std::vector<std::string> pass_names, double timestamp_period_ns,
                           std::uint32_t valid_bits, bool supported, std::size_t window,
                           std::uint32_t frames_in_flight)
    : m_names(std::move(pass_names)), m_period_ns(timestamp_period_ns),
      m_valid_bits(supported ? valid_bits : 0), m_mask(mask_of(m_valid_bits)),
      m_frames_in_flight(frames_in_flight), m_supported(supported && valid_bits > 0) {
    INK_CHECK(!m_names.empty(), "GpuPassTimes: no passes");
    INK_CHECK(valid_bits <= 64, "GpuPassTimes: timestampValidBits above 64");
    INK_CHECK(frames_in_flight >= 1, "GpuPassTimes: frames_in_flight must be at least 1");
    INK_CHECK(!m_supported || (std::isfinite(timestamp_period_ns) && timestamp_period_ns > 0.0),
              "GpuPassTimes: timestampPeriod must be positive");
    for (std::size_t i = 0; i < m_names.size(); ++i) {
        INK_CHECK(!m_names[i].empty(), "GpuPassTimes: empty pass name");
        INK_CHECK(std::count(m_names.begin(), m_names.end(), m_names[i]) == 1,
                  "GpuPassTimes: duplicate pass name");
    }
    m_stats.reserve(m_names.size());
    for (std::size_t i = 0; i < m_names.size(); ++i) {
        m_stats.emplace_back(window);
    }
    m_last_ms.assign(m_names.size(), std::numeric_limits<double>::quiet_NaN());
    m_slots.assign(frames_in_flight, std::nullopt);
    m_scratch_ns.assign(m_names.size(), 0);
}

std::optional<std::uint64_t> GpuPassTimes::begin_frame(std::uint64_t frame_index) {
    INK_CHECK(!m_newest_begun || frame_index > *m_newest_begun,
              "GpuPassTimes::begin_frame: frame indices must increase");
    m_newest_begun = frame_index;
    if (!m_supported) {
        return std::nullopt;
    }
    const auto due = std::exchange(m_slots[slot(frame_index)], frame_index);
    // Frames begun elsewhere (a screenshot's own device frame) shift the slots: a pending frame
    // older than one already resolved can no longer be recorded in order. It is lost.
    if (due && m_last_resolved && *due <= *m_last_resolved) {
        ++m_frames_unavailable;
        return std::nullopt;
    }
    return due;
}

std::size_t GpuPassTimes::slot(std::uint64_t frame_index) const {
    return static_cast<std::size_t>(frame_index % m_frames_in_flight);
}

void GpuPassTimes::advance_frame(std::uint64_t frame_index) {
    INK_CHECK(!m_last_resolved || frame_index > *m_last_resolved,
              "GpuPassTimes: frames must be recorded in increasing order, each once");
    INK_CHECK(!m_newest_begun || frame_index <= *m_newest_begun,
              "GpuPassTimes: recording a frame that was never begun");
    m_last_resolved = frame_index;
}

double GpuPassTimes::ticks_to_ns(std::uint64_t begin, std::uint64_t end, std::uint64_t mask,
                                 double period_ns) {
    INK_CHECK(mask != 0 && (mask & (mask + 1)) == 0, "ticks_to_ns: mask must be 2^k - 1");
    // Unsigned subtraction is modulo 2^64; masking the result makes it modulo 2^k.
    const std::uint64_t delta = ((end & mask) - (begin & mask)) & mask;
    return static_cast<double>(delta) * period_ns;
}

void GpuPassTimes::record(std::uint64_t frame_index,
                          std::span<const std::uint64_t> begin_end_ticks) {
    INK_CHECK(m_supported, "GpuPassTimes::record: the device has no timestamp support");
    INK_CHECK(begin_end_ticks.size() == 2 * m_names.size(),
              "GpuPassTimes::record: need a begin and an end tick per pass");
    advance_frame(frame_index);
    // Convert every pass before touching the statistics, so a garbage frame leaves none.
    std::vector<std::int64_t>& ns = m_scratch_ns;
    for (std::size_t i = 0; i < m_names.size(); ++i) {
        const double t =
            ticks_to_ns(begin_end_ticks[2 * i], begin_end_ticks[2 * i + 1], m_mask, m_period_ns);
        if (!(t <= MAX_PASS_NS)) {
            if (!m_warned_garbage) {
                ink::log::warn("timing",
                               "GPU pass '{}' of frame {} reads {} ns; timestamps of "
                               "that frame ignored (reported once)",
                               m_names[i], frame_index, t);
                m_warned_garbage = true;
            }
            ++m_frames_unavailable;
            return;
        }
        ns[i] = std::llround(t);
    }
    for (std::size_t i = 0; i < m_names.size(); ++i) {
        m_stats[i].add_frame_ns(ns[i]);
        m_last_ms[i] = ns_to_ms(ns[i]);
    }
    m_last_frame = frame_index;
    ++m_frames_recorded;
}

void GpuPassTimes::record_unavailable(std::uint64_t frame_index) {
    advance_frame(frame_index);
    ++m_frames_unavailable;
}

GpuTimingState GpuPassTimes::state() const {
    if (!m_supported) {
        return GpuTimingState::Unsupported;
    }
    return m_frames_recorded == 0 ? GpuTimingState::Pending : GpuTimingState::Available;
}

std::size_t GpuPassTimes::index_of(std::string_view name) const {
    const auto it = std::find(m_names.begin(), m_names.end(), name);
    INK_CHECK(it != m_names.end(), "GpuPassTimes: no pass of that name");
    return static_cast<std::size_t>(it - m_names.begin());
}

bool GpuPassTimes::has_pass(std::string_view name) const {
    return std::find(m_names.begin(), m_names.end(), name) != m_names.end();
}

std::optional<FrameSummary> GpuPassTimes::pass(std::string_view name) const {
    const std::size_t i = index_of(name);
    if (!available()) {
        return std::nullopt;
    }
    return m_stats[i].window();
}

std::optional<FrameSummary> GpuPassTimes::pass_total(std::string_view name) const {
    const std::size_t i = index_of(name);
    if (!available()) {
        return std::nullopt;
    }
    return m_stats[i].total();
}

double GpuPassTimes::last_ms(std::string_view name) const {
    return m_last_ms[index_of(name)];
}

double GpuPassTimes::last_sum_ms() const {
    if (!available()) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    std::int64_t sum = 0;
    for (const FrameStats& s : m_stats) {
        sum += s.last_ns();
    }
    return ns_to_ms(sum);
}

const FrameStats& GpuPassTimes::stats(std::string_view name) const {
    return m_stats[index_of(name)];
}

std::optional<std::uint64_t> GpuPassTimes::latency_frames() const {
    if (!m_newest_begun || !m_last_frame || *m_newest_begun < *m_last_frame) {
        return std::nullopt;
    }
    return *m_newest_begun - *m_last_frame;
}

} // namespace ink::timing
