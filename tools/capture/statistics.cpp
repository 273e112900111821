#include "statistics.hpp"

#include <ink/core/check.hpp>
#include <ink/timing/rolling_window.hpp>

#include <algorithm>
#include <limits>

namespace ink::capture {
namespace {

std::int64_t median_ns(std::vector<std::int64_t> values) {
    if (values.empty()) {
        return 0;
    }
    std::sort(values.begin(), values.end());
    return values[timing::nearest_rank(values.size(), 50.0) - 1];
}

// Per-round ratios of segment `s`'s median to segment `base`'s and their summary; nullopt when no
// round has both.
std::optional<RatioSummary> ratio_to(const std::vector<StyleStats>& stats, std::size_t s,
                                     std::size_t base, std::size_t rounds) {
    RatioSummary ratio;
    for (std::size_t r = 0; r < rounds; ++r) {
        const std::int64_t own = stats[s].round_median_ns[r];
        const std::int64_t other = stats[base].round_median_ns[r];
        // A segment against itself is exactly 1. A round without a baseline median (no frames,
        // or a clock that did not move) has no ratio and is left out.
        if (s == base) {
            ratio.rounds.push_back(1.0);
        } else if (other > 0) {
            ratio.rounds.push_back(static_cast<double>(own) / static_cast<double>(other));
        }
    }
    if (ratio.rounds.empty()) {
        return std::nullopt;
    }
    ratio.median = nearest_rank_median(ratio.rounds);
    ratio.min = *std::min_element(ratio.rounds.begin(), ratio.rounds.end());
    ratio.max = *std::max_element(ratio.rounds.begin(), ratio.rounds.end());
    return ratio;
}

} // namespace

timing::FrameSummary summarize(std::span<const std::int64_t> durations_ns) {
    if (durations_ns.empty()) {
        return {};
    }
    // A window exactly as long as the set: the timing module's exact figures, no copy of its
    // percentile or FPS definitions here. No budget applies to a capture.
    timing::RollingWindow window(durations_ns.size(), std::numeric_limits<std::int64_t>::max());
    for (const std::int64_t ns : durations_ns) {
        window.add(ns);
    }
    return window.summary();
}

double nearest_rank_median(std::vector<double> values) {
    INK_CHECK(!values.empty(), "nearest_rank_median of nothing");
    std::sort(values.begin(), values.end());
    return values[timing::nearest_rank(values.size(), 50.0) - 1];
}

std::optional<std::size_t> baseline_index(const CaptureResult& result) {
    const auto it = std::find(result.styles.begin(), result.styles.end(), BASELINE_STYLE);
    if (it == result.styles.end()) {
        return std::nullopt;
    }
    return static_cast<std::size_t>(it - result.styles.begin());
}

std::vector<StyleStats> compute_stats(const CaptureResult& result) {
    const std::size_t rounds = static_cast<std::size_t>(std::max(result.options.rounds, 0));
    std::vector<StyleStats> stats(result.styles.size());
    for (std::size_t s = 0; s < result.styles.size(); ++s) {
        StyleStats& st = stats[s];
        st.name = result.styles[s];
        std::vector<std::int64_t> all;
        std::vector<std::vector<std::int64_t>> by_round(rounds);
        std::vector<std::vector<std::int64_t>> by_pass(result.passes.size());
        std::vector<std::int64_t> totals;
        bool first = true;
        for (const FrameRecord& f : result.frames) {
            if (f.style != s) {
                continue;
            }
            all.push_back(f.cpu_ns);
            if (f.round < rounds) {
                by_round[f.round].push_back(f.cpu_ns);
            }
            if (f.gpu_valid) {
                std::int64_t sum = 0;
                for (std::size_t p = 0; p < result.passes.size() && p < f.gpu_ns.size(); ++p) {
                    by_pass[p].push_back(f.gpu_ns[p]);
                    sum += f.gpu_ns[p];
                }
                totals.push_back(sum);
            }
            st.draws.min = first ? f.draws : std::min(st.draws.min, f.draws);
            st.draws.max = first ? f.draws : std::max(st.draws.max, f.draws);
            st.pipeline_binds.min =
                first ? f.pipeline_binds : std::min(st.pipeline_binds.min, f.pipeline_binds);
            st.pipeline_binds.max =
                first ? f.pipeline_binds : std::max(st.pipeline_binds.max, f.pipeline_binds);
            first = false;
        }
        st.cpu = summarize(all);
        for (const auto& r : by_round) {
            st.round_median_ns.push_back(median_ns(r));
        }
        for (const auto& p : by_pass) {
            st.gpu.push_back(p.empty() ? std::nullopt : std::optional(summarize(p)));
        }
        st.gpu_frames = totals.size();
        if (!totals.empty()) {
            st.gpu_total = summarize(totals);
        }
    }

    const auto base = baseline_index(result);
    for (std::size_t s = 0; s < stats.size(); ++s) {
        if (base) {
            stats[s].ratio = ratio_to(stats, s, *base, rounds);
        }
        if (const auto own = no_outline_index(result, s)) {
            stats[s].outline_ratio = ratio_to(stats, s, *own, rounds);
        }
    }
    return stats;
}

std::optional<std::size_t> no_outline_index(const CaptureResult& result, std::size_t segment) {
    const std::string& name = result.styles[segment];
    const std::size_t plus = name.find('+');
    if (plus == std::string::npos) {
        return std::nullopt;
    }
    const auto it = std::find(result.styles.begin(), result.styles.end(), name.substr(0, plus));
    if (it == result.styles.end()) {
        return std::nullopt;
    }
    return static_cast<std::size_t>(it - result.styles.begin());
}

} // namespace ink::capture
