#pragma once
// The one logging facade: every line carries a module tag ("gpu", "assets", ...).
// Backed by spdlog; validation-layer messages come through the same sink.

#include <spdlog/spdlog.h>

#include <string_view>
#include <utility>

namespace ink::log {

/// Severity threshold for the facade; messages below it are dropped.
enum class Level { Trace, Debug, Info, Warn, Error, Off };

/// Sets the threshold (default Info; INK_LOG_LEVEL=trace|debug|info|warn|error|off overrides).
void set_level(Level level);

/// The shared spdlog logger (stderr, colour on a terminal).
spdlog::logger& logger();

template <class... Args>
void trace(std::string_view tag, spdlog::format_string_t<Args...> fmt, Args&&... args) {
    logger().trace("[{}] {}", tag, fmt::format(fmt, std::forward<Args>(args)...));
}
template <class... Args>
void debug(std::string_view tag, spdlog::format_string_t<Args...> fmt, Args&&... args) {
    logger().debug("[{}] {}", tag, fmt::format(fmt, std::forward<Args>(args)...));
}
template <class... Args>
void info(std::string_view tag, spdlog::format_string_t<Args...> fmt, Args&&... args) {
    logger().info("[{}] {}", tag, fmt::format(fmt, std::forward<Args>(args)...));
}
template <class... Args>
void warn(std::string_view tag, spdlog::format_string_t<Args...> fmt, Args&&... args) {
    logger().warn("[{}] {}", tag, fmt::format(fmt, std::forward<Args>(args)...));
}
template <class... Args>
void error(std::string_view tag, spdlog::format_string_t<Args...> fmt, Args&&... args) {
    logger().error("[{}] {}", tag, fmt::format(fmt, std::forward<Args>(args)...));
}

} // namespace ink::log
