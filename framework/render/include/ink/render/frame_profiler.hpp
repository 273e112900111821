#pragma once
// FrameProfiler: the per-frame timing bookkeeping every app needs - CPU frame times
// (FrameTimer), GPU pass times two frames later (GpuPassTimes, from the Device's completed
// timestamps and the Renderer's per-frame pass indices) and the command counters - in one place,
// with a JSON export for the capture tool. See docs/timing.md ("FrameProfiler").

#include <ink/gpu/command_list.hpp>
#include <ink/gpu/device.hpp>
#include <ink/render/renderer.hpp>
#include <ink/timing/clock.hpp>
#include <ink/timing/frame_stats.hpp>
#include <ink/timing/frame_timer.hpp>
#include <ink/timing/gpu_pass_times.hpp>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ink::render {

/// Timestamp index of each timed pass's begin in one frame (UINT32_MAX: the pass did not run).
using PassTimestamps = std::vector<std::uint32_t>;

/// One frame whose GPU times arrived: its passes next to the CPU figures of the same frame.
struct GpuFrameSample {
    std::uint64_t serial = 0;          ///< the frame's Device serial
    std::vector<std::int64_t> pass_ns; ///< per pass, in FrameProfiler::pass_names() order
    std::int64_t sum_ns = 0;           ///< sum of pass_ns
    /// CPU clock from frame_recorded() (before the submit) to the begin_frame() that collected
    /// the results (after the fence wait): every GPU command of the frame ran inside it.
    std::int64_t in_flight_ns = 0;
    std::int64_t cpu_frame_ns = 0; ///< the frame's FrameTimer frame time (0 if never ended)
    std::int64_t cpu_busy_ns = 0;  ///< the frame's begin_frame() -> end_frame() time
};

/// Per-frame CPU, GPU and command-count statistics. Call, each frame:
///   device.begin_frame(); profiler.begin_frame(device); ...; renderer.record(...);
///   profiler.frame_recorded(renderer, cmd); presenter.present(); profiler.end_frame();
/// The profiler consumes Device::take_completed_timestamps(): nothing else should call it.
class FrameProfiler {
  public:
    /// Times the passes named `passes` (unique; usually Renderer::pass_names()) with `clock`
    /// (which must outlive the profiler) on a device described by `device`. A listed pass that a
    /// frame did not run (no overlay: no "hud") counts 0 ns in that frame.
    FrameProfiler(const timing::Clock& clock, const gpu::DeviceInfo& device,
                  std::vector<std::string> passes, std::size_t window = timing::DEFAULT_WINDOW,
                  double budget_ms = timing::DEFAULT_BUDGET_MS);

    /// Call right after Device::begin_frame(): starts the CPU frame and records the GPU times
    /// of the frame whose results that begin_frame() collected (frame N-2).
    void begin_frame(gpu::Device& device);
    /// The same without a Device: `serial` is the frame being begun, `completed` what
    /// Device::take_completed_timestamps() returned (for tests and replays).
    void begin_frame(std::uint64_t serial, std::optional<gpu::CompletedTimestamps> completed);
    /// Call after Renderer::record() and before the frame is submitted (Presenter::present()).
    void frame_recorded(const Renderer& renderer, const gpu::CommandList& commands);
    /// The same from the parts: each timed pass's begin timestamp (pass_names() order) and the
    /// frame's counters.
    void frame_recorded(const PassTimestamps& pass_timestamps, const gpu::CommandStats& stats);
    /// Call after the frame was presented (or abandoned): ends the CPU frame.
    void end_frame();

    /// CPU frame timer (frame times, busy time).
    [[nodiscard]] const timing::FrameTimer& cpu() const { return m_timer; }
    /// CPU frame statistics (rolling window and totals).
    [[nodiscard]] const timing::FrameStats& cpu_stats() const { return m_timer.stats(); }
    /// GPU pass statistics; two frames behind the CPU ones.
    [[nodiscard]] const timing::GpuPassTimes& gpu() const { return m_gpu; }
    /// The timed passes, in GpuPassTimes order.
    [[nodiscard]] const std::vector<std::string>& pass_names() const { return m_gpu.pass_names(); }
    /// Counters of the last recorded frame (zeros before the first).
    [[nodiscard]] const gpu::CommandStats& last_commands() const { return m_last_commands; }
    /// Serial of the frame last_commands() belongs to (nullopt before the first).
    [[nodiscard]] std::optional<std::uint64_t> last_commands_serial() const {
        return m_last_commands_serial;
    }
    /// The newest frame whose GPU times were recorded, with its CPU figures.
    [[nodiscard]] const std::optional<GpuFrameSample>& last_gpu_sample() const {
        return m_last_sample;
    }
    /// The device's name (for the HUD and reports).
    [[nodiscard]] const std::string& device_name() const { return m_device_name; }
    /// The serial begun last (nullopt before the first begin_frame()).
    [[nodiscard]] std::optional<std::uint64_t> current_serial() const { return m_current; }

    /// {"device", "cpu": FrameStats, "cpu_last_busy_ms", "gpu": GpuPassTimes,
    ///  "commands": {"serial", "draws", "pipeline_binds", "descriptor_binds", "triangles"},
    ///  "last_gpu_frame": {"serial", "sum_ms", "in_flight_ms", "cpu_frame_ms"} | null}.
    [[nodiscard]] nlohmann::json to_json() const;

  private:
    // What the CPU knows of a frame until its GPU times arrive (frames in flight + current).
    struct FrameRecord {
        std::uint64_t serial = 0;
        PassTimestamps passes{};
        std::int64_t recorded_ns = 0;
        std::int64_t cpu_frame_ns = 0;
        std::int64_t cpu_busy_ns = 0;
        bool recorded = false;
    };
    FrameRecord* find(std::uint64_t serial);
    void resolve(std::uint64_t serial, const std::optional<gpu::CompletedTimestamps>& completed,
                 std::int64_t observed_ns);

    const timing::Clock* m_clock;
    timing::FrameTimer m_timer;
    timing::GpuPassTimes m_gpu;
    std::vector<std::size_t> m_renderer_index; // per timed pass: its index in the renderer
    std::size_t m_renderer_passes = 0;         // pass count m_renderer_index was made for
    PassTimestamps m_mapped;                   // frame_recorded(renderer)'s reordered stamps
    std::vector<std::uint64_t> m_ticks;        // record()'s begin/end pairs; sized once
    std::array<FrameRecord, gpu::FRAMES_IN_FLIGHT + 1> m_frames{};
    std::optional<std::uint64_t> m_current;
    std::optional<std::uint64_t> m_last_commands_serial;
    gpu::CommandStats m_last_commands;
    std::optional<GpuFrameSample> m_last_sample;
    std::string m_device_name;
};

/// nlohmann ADL hook: `nlohmann::json j = profiler;`.
void to_json(nlohmann::json& j, const FrameProfiler& profiler);

} // namespace ink::render
