#include <ink/timing/export.hpp>

#include <cmath>

namespace ink::timing {

namespace {

nlohmann::json number_or_null(double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

} // namespace

nlohmann::json to_json(const FrameSummary& s) {
    const bool any = s.frames > 0;
    const auto figure = [any](double v) { return any ? nlohmann::json(v) : nlohmann::json(); };
    return nlohmann::json{
        {"frames", s.frames},
        {"elapsed_ns", s.elapsed_ns},
        {"elapsed_ms", s.elapsed_ms},
        {"min_ms", figure(s.min_ms)},
        {"mean_ms", figure(s.mean_ms)},
        {"median_ms", figure(s.median_ms)},
        {"p95_ms", figure(s.p95_ms)},
        {"p99_ms", figure(s.p99_ms)},
        {"max_ms", figure(s.max_ms)},
        {"stddev_ms", figure(s.stddev_ms)},
        // FPS of zero elapsed time is undefined: null, not the struct's placeholder 0.
        {"fps", s.elapsed_ns > 0 ? nlohmann::json(s.fps) : nlohmann::json()},
        {"over_budget", s.over_budget},
        {"budget_ms", s.budget_ms},
        {"exact_percentiles", s.exact_percentiles},
    };
}

nlohmann::json to_json(const FrameStats& stats) {
    return nlohmann::json{
        {"budget_ms", stats.budget_ms()},
        {"window_frames", stats.window_capacity()},
        {"window", to_json(stats.window())},
        {"total", to_json(stats.total())},
    };
}

nlohmann::json to_json(const GpuPassTimes& gpu) {
    nlohmann::json passes = nlohmann::json::array();
    for (const std::string& name : gpu.pass_names()) {
        const auto window = gpu.pass(name);
        const auto total = gpu.pass_total(name);
        passes.push_back({
            {"name", name},
            {"last_ms", number_or_null(gpu.last_ms(name))},
            {"window", window ? to_json(*window) : nlohmann::json()},
            {"total", total ? to_json(*total) : nlohmann::json()},
        });
    }
    const auto last = gpu.last_frame();
    return nlohmann::json{
        {"state", std::string(to_string(gpu.state()))},
        {"supported", gpu.supported()},
        {"timestamp_period_ns",
         gpu.supported() ? nlohmann::json(gpu.timestamp_period_ns()) : nlohmann::json()},
        {"valid_bits", gpu.valid_bits()},
        {"frames_in_flight", gpu.frames_in_flight()},
        {"frames_recorded", gpu.frames_recorded()},
        {"frames_unavailable", gpu.frames_unavailable()},
        {"last_frame", last ? nlohmann::json(*last) : nlohmann::json()},
        {"last_sum_ms", number_or_null(gpu.last_sum_ms())},
        {"passes", std::move(passes)},
    };
}

nlohmann::json to_json(const FixedStep& step) {
    return nlohmann::json{
        {"hz", step.hz()},
        {"step_ns", step.step_ns()},
        {"max_steps", step.max_steps()},
        {"total_steps", step.total_steps()},
        {"capped_frames", step.capped_frames()},
        {"dropped_ns", step.dropped_ns()},
        {"alpha", step.alpha()},
    };
}

void to_json(nlohmann::json& j, const FrameSummary& summary) {
    j = to_json(summary);
}
void to_json(nlohmann::json& j, const FrameStats& stats) {
    j = to_json(stats);
}
void to_json(nlohmann::json& j, const GpuPassTimes& gpu) {
    j = to_json(gpu);
}
void to_json(nlohmann::json& j, const FixedStep& step) {
    j = to_json(step);
}

} // namespace ink::timing
