#pragma once
// Inline-SVG charts for report.html: a frame-time line chart per style and a bar chart of
// ratios to plain with min-max whiskers. Plain strings, no script: the page works offline.

#include <string>
#include <string_view>
#include <vector>

namespace ink::capture {

/// Text escaped for HTML and SVG (&, <, >, ", ').
std::string escape(std::string_view text);

/// `value` with `decimals` digits after the point.
std::string fixed(double value, int decimals);

/// The colour a style is drawn in everywhere in the report (by its position).
std::string style_color(std::size_t index);

/// "Round" steps for an axis from 0 to at least `max`: 1, 2, 2.5 or 5 times a power of ten,
/// about `target` ticks. Returns the tick values, starting at 0; the last is >= max.
std::vector<double> nice_ticks(double max, int target = 5);

/// One round's line on a frame-time chart.
struct Series {
    std::string label;        ///< legend text ("round 1")
    std::vector<double> y_ms; ///< one value per frame, frame index = position
};

/// A frame-time chart: CPU frame time (ms) over the frame index, one line per round, a
/// dashed line at `median_ms`; y from 0 to `y_max_ms` (shared across styles so the charts
/// compare at a glance).
std::string frame_time_chart(const std::vector<Series>& series, double median_ms, double y_max_ms,
                             const std::string& color);

/// One bar of the ratio chart.
struct RatioBar {
    std::string name;
    std::string color;
    double median = 0.0;
    double min = 0.0;
    double max = 0.0;
};

/// Horizontal bars of the median ratio with min-max whiskers and a reference line at 1.0.
std::string ratio_chart(const std::vector<RatioBar>& bars);

} // namespace ink::capture
