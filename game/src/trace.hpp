#pragma once
// The trace of a run: CSV with the header `t,x,y,z,yaw,pitch,grounded` and one row per fixed
// step (t in simulated seconds at the end of the step; the feet position in metres, y up;
// yaw and pitch in degrees; grounded 0 or 1).

#include "controller.hpp"

#include <ink/core/result.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace ink::game {

/// The trace header line (without the newline).
inline constexpr const char* TRACE_HEADER = "t,x,y,z,yaw,pitch,grounded";

/// One trace row (without the newline), as the file holds it.
std::string trace_row(double t, const ControllerState& state);

/// Writes a trace file row by row.
class TraceWriter {
  public:
    /// Creates (or truncates) the file and writes the header; an error names the path.
    static Result<std::unique_ptr<TraceWriter>> open(const std::filesystem::path& path);
    TraceWriter(const TraceWriter&) = delete;
    TraceWriter& operator=(const TraceWriter&) = delete;
    ~TraceWriter();

    /// Appends one row.
    void row(double t, const ControllerState& state);
    /// Flushes and closes; an error when any write failed.
    Result<void> close();

  private:
    TraceWriter() = default;
    std::FILE* m_file = nullptr;
    std::filesystem::path m_path;
    bool m_failed = false;
};

} // namespace ink::game
