#include "trace.hpp"

#include <cerrno>
#include <cstring>

namespace ink::game {

std::string trace_row(double t, const ControllerState& s) {
    char buf[160];
    std::snprintf(buf, sizeof(buf), "%.6f,%.5f,%.5f,%.5f,%.4f,%.4f,%d", t,
                  static_cast<double>(s.feet.x), static_cast<double>(s.feet.y),
                  static_cast<double>(s.feet.z), static_cast<double>(s.yaw_deg),
                  static_cast<double>(s.pitch_deg), s.grounded ? 1 : 0);
    return buf;
}

Result<std::unique_ptr<TraceWriter>> TraceWriter::open(const std::filesystem::path& path) {
    std::unique_ptr<TraceWriter> w(new TraceWriter());
    w->m_path = path;
    w->m_file = std::fopen(path.c_str(), "w");
    if (w->m_file == nullptr) {
        return error(ErrorKind::InvalidInput,
                     path.string() + ": cannot write the trace (" + std::strerror(errno) + ")");
    }
    w->m_failed = std::fprintf(w->m_file, "%s\n", TRACE_HEADER) < 0;
    return w;
}

TraceWriter::~TraceWriter() {
    if (m_file != nullptr) {
        std::fclose(m_file);
    }
}

void TraceWriter::row(double t, const ControllerState& state) {
    if (m_file != nullptr && std::fprintf(m_file, "%s\n", trace_row(t, state).c_str()) < 0) {
        m_failed = true;
    }
}

Result<void> TraceWriter::close() {
    if (m_file == nullptr) {
        return {};
    }
    const bool closed = std::fclose(m_file) == 0;
    m_file = nullptr;
    if (m_failed || !closed) {
        return error(ErrorKind::Io, m_path.string() + ": writing the trace failed");
    }
    return {};
}

} // namespace ink::game
