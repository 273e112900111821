#pragma once
// Per-style figures of a capture: CPU frame time summary (the timing module's definitions:
// nearest-rank percentiles, FPS = frames / elapsed), GPU ms per pass, command counts, and the
// ratio to plain (and of an outlined segment to the same style without outline) from per-round
// medians. See docs/capture.md ("How the numbers are made").

#include "capture_types.hpp"

#include <ink/timing/frame_summary.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ink::capture {

/// FrameSummary of a set of durations (exact: every figure from the values themselves).
timing::FrameSummary summarize(std::span<const std::int64_t> durations_ns);

/// Nearest-rank median of values (the lower middle one for even counts); values not empty.
double nearest_rank_median(std::vector<double> values);

/// A style's ratio to plain: one per round, and their nearest-rank median, min and max.
struct RatioSummary {
    std::vector<double> rounds;
    double median = 0.0;
    double min = 0.0;
    double max = 0.0;
};

/// Smallest and largest of a per-frame counter.
struct CountRange {
    std::uint32_t min = 0;
    std::uint32_t max = 0;
};

/// Everything the report says about one style.
struct StyleStats {
    std::string name;
    timing::FrameSummary cpu;                  ///< every measured frame of every round
    std::vector<std::int64_t> round_median_ns; ///< median CPU frame time per round
    /// Per CaptureResult::passes entry, over the frames whose GPU times arrived.
    std::vector<std::optional<timing::FrameSummary>> gpu;
    std::optional<timing::FrameSummary> gpu_total; ///< sum of the passes, per frame
    std::size_t gpu_frames = 0;                    ///< frames with GPU times
    std::optional<RatioSummary> ratio;             ///< nullopt without plain in the capture
    /// "style+outline" segments: the ratio to the same style without outline (when captured).
    std::optional<RatioSummary> outline_ratio;
    CountRange draws;
    CountRange pipeline_binds;
};

/// The figures of every style, in CaptureResult::styles order. Ratios are filled only when
/// BASELINE_STYLE was captured; plain's own ratio is exactly 1.0 in every round.
std::vector<StyleStats> compute_stats(const CaptureResult& result);

/// The segment of the same style without outline ("cel-hsl" for "cel-hsl+hull"), if captured;
/// nullopt for a segment without outline.
std::optional<std::size_t> no_outline_index(const CaptureResult& result, std::size_t segment);

/// Index of BASELINE_STYLE in result.styles, if captured.
std::optional<std::size_t> baseline_index(const CaptureResult& result);

} // namespace ink::capture
