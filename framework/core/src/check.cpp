#include <ink/core/check.hpp>

#include <cstdio>
#include <cstdlib>

namespace ink::detail {

void check_failed(const char* file, int line, const char* expr, const char* message) {
    std::fprintf(stderr, "%s:%d: check failed: %s (%s)\n", file, line, message, expr);
    std::fflush(stderr);
    std::abort();
}

} // namespace ink::detail
