#include "diagnostics.hpp"

#include <ink/core/log.hpp>

#include <algorithm>

namespace ink::assets::detail {

std::string json_path(std::string_view array, std::size_t index) {
    std::string path(1, '/');
    path.append(array).append(1, '/').append(std::to_string(index));
    return path;
}

std::string Diagnostics::format(std::string_view path, std::string_view message) const {
    std::string line = m_file;
    line += ": ";
    if (!path.empty()) {
        line += path;
        line += ": ";
    }
    line += message;
    // One line per message: tools print errors on a single stderr line.
    std::replace(line.begin(), line.end(), '\n', ' ');
    return line;
}

void Diagnostics::error(std::string_view path, std::string_view message, ErrorKind kind) {
    if (m_error_count++ == 0) {
        m_first_kind = kind;
    }
    if (m_errors.size() < 20) {
        m_errors.push_back(format(path, message));
    }
}

void Diagnostics::warn(std::string_view path, std::string_view message) {
    if (m_warnings.size() >= MAX_WARNINGS) {
        ++m_dropped;
        return;
    }
    std::string line = format(path, message);
    if (m_seen.insert(line).second) {
        m_warnings.push_back(std::move(line));
    }
}

std::vector<std::string> Diagnostics::take_warnings() {
    if (m_dropped > 0) {
        m_warnings.push_back(m_file + ": " + std::to_string(m_dropped) + " more warnings");
        m_dropped = 0;
    }
    m_seen.clear();
    return std::move(m_warnings);
}

Error Diagnostics::to_error() const {
    if (m_errors.empty()) {
        return ink::error(ErrorKind::Internal, m_file + ": failed without a recorded error");
    }
    for (std::size_t i = 1; i < m_errors.size(); ++i) {
        log::debug("assets", "also: {}", m_errors[i]);
    }
    std::string message = m_errors.front();
    if (m_error_count > 1) {
        message += " (and " + std::to_string(m_error_count - 1) + " more errors)";
    }
    return ink::error(m_first_kind, std::move(message));
}

} // namespace ink::assets::detail
