#include <ink/core/check.hpp>

#include <cstdio>
#include <cstdlib>

namespace ink::detail {

std::string check_failure_line(const char* file, int line, const char* expr, const char* message) {
    return std::string(file) + ":" + std::to_string(line) + ": check failed: " + message + " (" +
           expr + ")";
}

void check_failed(const char* file, int line, const char* expr, const char* message) {
    std::fprintf(stderr, "%s\n", check_failure_line(file, line, expr, message).c_str());
    std::fflush(stderr);
    std::abort();
}

} // namespace ink::detail
