#pragma once
// JSON export of the timing figures for the capture tool. A figure that does not exist (no
// frames yet, FPS of zero elapsed time, GPU timing unavailable) is written as null, never 0.
// Field meanings: docs/timing.md.

#include <ink/timing/fixed_step.hpp>
#include <ink/timing/frame_stats.hpp>
#include <ink/timing/frame_summary.hpp>
#include <ink/timing/gpu_pass_times.hpp>

#include <nlohmann/json.hpp>

namespace ink::timing {

/// {"frames", "elapsed_ns", "elapsed_ms", "min_ms", "mean_ms", "median_ms", "p95_ms",
/// "p99_ms", "max_ms", "stddev_ms", "fps", "over_budget", "budget_ms", "exact_percentiles"}.
[[nodiscard]] nlohmann::json to_json(const FrameSummary& summary);
/// {"budget_ms", "window_frames", "window": summary, "total": summary}.
[[nodiscard]] nlohmann::json to_json(const FrameStats& stats);
/// {"state", "supported", "timestamp_period_ns", "valid_bits", "frames_in_flight",
/// "frames_recorded", "frames_unavailable", "last_frame", "last_sum_ms",
/// "passes": [{"name", "last_ms", "window", "total"}]}.
[[nodiscard]] nlohmann::json to_json(const GpuPassTimes& gpu);
/// {"hz", "step_ns", "max_steps", "total_steps", "capped_frames", "dropped_ns", "alpha"}.
[[nodiscard]] nlohmann::json to_json(const FixedStep& step);

/// nlohmann ADL hook: `nlohmann::json j = summary;`.
void to_json(nlohmann::json& j, const FrameSummary& summary);
/// nlohmann ADL hook: `nlohmann::json j = stats;`.
void to_json(nlohmann::json& j, const FrameStats& stats);
/// nlohmann ADL hook: `nlohmann::json j = gpu;`.
void to_json(nlohmann::json& j, const GpuPassTimes& gpu);
/// nlohmann ADL hook: `nlohmann::json j = step;`.
void to_json(nlohmann::json& j, const FixedStep& step);

} // namespace ink::timing
