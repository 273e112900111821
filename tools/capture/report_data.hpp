#pragma once
// The report files: report.json (schema in docs/capture.md), report.csv (one row per measured
// frame), report.html (self-contained), the screenshots and the contact sheet.

#include "capture_types.hpp"
#include "statistics.hpp"

#include <ink/core/result.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace ink::capture {

/// Version of the report.json schema (bumped on incompatible changes).
inline constexpr int REPORT_SCHEMA = 1;

/// File name of a style's screenshot ("screenshot-cel-hsl.png"); characters other than
/// letters, digits, '-', '_' and '.' become '_'.
std::string screenshot_name(const std::string& style);

/// The report as JSON.
nlohmann::ordered_json report_json(const CaptureResult& result,
                                   const std::vector<StyleStats>& stats);

/// The per-frame CSV: style,round,frame,cpu_ms,gpu_<pass>_ms...,draws,pipeline_binds.
std::string report_csv(const CaptureResult& result);

/// The self-contained HTML page; `images` holds the PNG bytes of each style's screenshot.
std::string report_html(const CaptureResult& result, const std::vector<StyleStats>& stats,
                        const std::vector<std::string>& images);

/// Every screenshot side by side (rows of at most four), each labelled with its style name.
gpu::HostImage contact_sheet(const std::vector<gpu::HostImage>& shots,
                             const std::vector<std::string>& names);

/// Milliseconds with 6 decimals (whole nanoseconds, exact).
std::string format_ms(std::int64_t ns);

/// RFC 4648 base64 of bytes (for data: URIs).
std::string base64(const std::string& bytes);

} // namespace ink::capture
