#include <ink/core/check.hpp>
#include <ink/render/frame_profiler.hpp>
#include <ink/timing/export.hpp>

#include <algorithm>
#include <iterator>
#include <utility>

namespace ink::render {

FrameProfiler::FrameProfiler(const timing::Clock& clock, const gpu::DeviceInfo& device,
                             std::vector<std::string> passes, std::size_t window, double budget_ms)
    : m_clock(&clock), m_timer(clock, window, budget_ms),
      m_gpu(passes, device.timestamp_period_ns, device.timestamp_valid_bits, device.timestamps,
            window, gpu::FRAMES_IN_FLIGHT),
      m_device_name(device.name) {
    m_ticks.assign(2 * m_gpu.pass_names().size(), 0);
    for (FrameRecord& f : m_frames) {
        f.passes.assign(m_gpu.pass_names().size(), UINT32_MAX);
    }
}

FrameProfiler::FrameRecord* FrameProfiler::find(std::uint64_t serial) {
    FrameRecord& r = m_frames[serial % m_frames.size()];
    return r.serial == serial ? &r : nullptr;
}

void FrameProfiler::begin_frame(gpu::Device& device) {
    // Device::begin_frame() already waited for this slot's previous frame and collected its
    // timestamps; reading them here costs no stall.
    begin_frame(device.frame_serial(), device.take_completed_timestamps());
}

void FrameProfiler::begin_frame(std::uint64_t serial,
                                std::optional<gpu::CompletedTimestamps> completed) {
    INK_CHECK(!m_current || serial > *m_current, "FrameProfiler: frame serials must increase");
    m_timer.begin_frame();
    // Read after the fence wait that made frame N-2's results available: the end of the
    // CPU-side interval that contains all of that frame's GPU work.
    const std::int64_t observed_ns = m_clock->now_ns();
    if (const auto due = m_gpu.begin_frame(serial)) {
        resolve(*due, completed, observed_ns);
    }
    m_current = serial;
    FrameRecord& record = m_frames[serial % m_frames.size()];
    PassTimestamps passes = std::move(record.passes); // keep its capacity: no per-frame malloc
    record = FrameRecord{serial};
    record.passes = std::move(passes);
    std::fill(record.passes.begin(), record.passes.end(), UINT32_MAX);
}

void FrameProfiler::resolve(std::uint64_t serial,
                            const std::optional<gpu::CompletedTimestamps>& completed,
                            std::int64_t observed_ns) {
    const FrameRecord* frame = find(serial);
    // No results (an abandoned frame, queries not all written) or results of another frame:
    // the frame is unavailable, never zeros.
    if (frame == nullptr || !frame->recorded || !completed || completed->serial != serial) {
        m_gpu.record_unavailable(serial);
        return;
    }
    const std::size_t count = m_gpu.pass_names().size();
    for (std::size_t i = 0; i < count; ++i) {
        const std::uint32_t begin = frame->passes[i];
        if (begin == UINT32_MAX) {
            // The frame did not run this pass (e.g. no overlay): it took no GPU time.
            m_ticks[2 * i] = 0;
            m_ticks[2 * i + 1] = 0;
            continue;
        }
        if (std::size_t{begin} + 1 >= completed->ticks.size()) {
            m_gpu.record_unavailable(serial); // the frame ran out of queries
            return;
        }
        m_ticks[2 * i] = completed->ticks[begin];
        m_ticks[2 * i + 1] = completed->ticks[begin + 1];
    }
    m_gpu.record(serial, m_ticks);
    if (m_gpu.last_frame() != serial) {
        return; // GpuPassTimes rejected the ticks as garbage and counted the frame unavailable
    }
    if (!m_last_sample) {
        m_last_sample.emplace();
    }
    GpuFrameSample& s = *m_last_sample;
    s.serial = serial;
    s.pass_ns.resize(count);
    s.sum_ns = 0;
    for (std::size_t i = 0; i < count; ++i) {
        s.pass_ns[i] = m_gpu.stats(m_gpu.pass_names()[i]).last_ns();
        s.sum_ns += s.pass_ns[i];
    }
    s.in_flight_ns = observed_ns - frame->recorded_ns;
    s.cpu_frame_ns = frame->cpu_frame_ns;
    s.cpu_busy_ns = frame->cpu_busy_ns;
}

void FrameProfiler::frame_recorded(const Renderer& renderer, const gpu::CommandList& commands) {
    const std::span<const std::uint32_t> stamps = renderer.pass_timestamps();
    if (m_renderer_passes != stamps.size()) {
        // The renderer's pass list changed (a plugin added a pass): match the names again.
        const std::vector<std::string> names = renderer.pass_names();
        m_renderer_index.clear();
        for (const std::string& name : m_gpu.pass_names()) {
            const auto it = std::find(names.begin(), names.end(), name);
            m_renderer_index.push_back(
                it == names.end() ? SIZE_MAX : static_cast<std::size_t>(it - names.begin()));
        }
        m_renderer_passes = stamps.size();
    }
    m_mapped.resize(m_renderer_index.size());
    for (std::size_t i = 0; i < m_renderer_index.size(); ++i) {
        const std::size_t r = m_renderer_index[i];
        m_mapped[i] = r < stamps.size() ? stamps[r] : UINT32_MAX;
    }
    frame_recorded(m_mapped, commands.stats());
}

void FrameProfiler::frame_recorded(const PassTimestamps& pass_timestamps,
                                   const gpu::CommandStats& stats) {
    INK_CHECK(m_current.has_value() && m_timer.in_frame(),
              "FrameProfiler::frame_recorded outside begin_frame()/end_frame()");
    INK_CHECK(pass_timestamps.size() == m_gpu.pass_names().size(),
              "FrameProfiler::frame_recorded: one timestamp index per timed pass");
    FrameRecord& f = m_frames[*m_current % m_frames.size()];
    std::copy(pass_timestamps.begin(), pass_timestamps.end(), f.passes.begin());
    // Read before the submit: the start of the interval that contains the frame's GPU work.
    f.recorded_ns = m_clock->now_ns();
    f.recorded = true;
    m_last_commands = stats;
    m_last_commands_serial = m_current;
}

void FrameProfiler::end_frame() {
    INK_CHECK(m_current.has_value(), "FrameProfiler::end_frame without begin_frame");
    FrameRecord& f = m_frames[*m_current % m_frames.size()];
    f.cpu_frame_ns = m_timer.end_frame();
    f.cpu_busy_ns = m_timer.last_busy_ns();
}

nlohmann::json FrameProfiler::to_json() const {
    nlohmann::json commands = nullptr;
    if (m_last_commands_serial) {
        commands = {{"serial", *m_last_commands_serial},
                    {"draws", m_last_commands.draws},
                    {"pipeline_binds", m_last_commands.pipeline_binds},
                    {"descriptor_binds", m_last_commands.descriptor_binds},
                    {"triangles", m_last_commands.triangles}};
    }
    nlohmann::json last = nullptr;
    if (m_last_sample) {
        last = {{"serial", m_last_sample->serial},
                {"sum_ms", timing::ns_to_ms(m_last_sample->sum_ns)},
                {"in_flight_ms", timing::ns_to_ms(m_last_sample->in_flight_ns)},
                {"cpu_frame_ms", m_last_sample->cpu_frame_ns > 0
                                     ? nlohmann::json(timing::ns_to_ms(m_last_sample->cpu_frame_ns))
                                     : nlohmann::json()}};
    }
    return nlohmann::json{
        {"device", m_device_name},
        {"cpu", timing::to_json(m_timer.stats())},
        {"cpu_last_busy_ms", m_timer.frames() > 0
                                 ? nlohmann::json(timing::ns_to_ms(m_timer.last_busy_ns()))
                                 : nlohmann::json()},
        {"gpu", timing::to_json(m_gpu)},
        {"commands", std::move(commands)},
        {"last_gpu_frame", std::move(last)},
    };
}

void to_json(nlohmann::json& j, const FrameProfiler& profiler) {
    j = profiler.to_json();
}

} // namespace ink::render
