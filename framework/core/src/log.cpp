#include <ink/core/log.hpp>

#include <spdlog/sinks/stdout_color_sinks.h>

#include <cstdlib>
#include <cstring>
#include <memory>

namespace ink::log {
namespace {

spdlog::level::level_enum to_spdlog(Level level) {
    switch (level) {
    case Level::Trace:
        return spdlog::level::trace;
    case Level::Debug:
        return spdlog::level::debug;
    case Level::Info:
        return spdlog::level::info;
    case Level::Warn:
        return spdlog::level::warn;
    case Level::Error:
        return spdlog::level::err;
    case Level::Off:
        return spdlog::level::off;
    }
    return spdlog::level::info;
}

std::shared_ptr<spdlog::logger> make_logger() {
    auto logger = std::make_shared<spdlog::logger>(
        "ink", std::make_shared<spdlog::sinks::stderr_color_sink_mt>());
    logger->set_pattern("%^%L%$ %v");
    logger->set_level(spdlog::level::info);
    if (const char* env = std::getenv("INK_LOG_LEVEL")) {
        logger->set_level(spdlog::level::from_str(env));
    }
    return logger;
}

} // namespace

spdlog::logger& logger() {
    static std::shared_ptr<spdlog::logger> instance = make_logger();
    return *instance;
}

void set_level(Level level) {
    logger().set_level(to_spdlog(level));
}

} // namespace ink::log
