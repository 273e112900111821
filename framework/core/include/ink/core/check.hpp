#pragma once
// INK_ASSERT: internal invariants, debug builds only.
// INK_CHECK: API misuse at module boundaries, always on; aborts with file:line and a message.

#include <string>

namespace ink::detail {
[[noreturn]] void check_failed(const char* file, int line, const char* expr, const char* message);
/// The line check_failed() prints (without the newline); the test harness matches it.
std::string check_failure_line(const char* file, int line, const char* expr, const char* message);
} // namespace ink::detail

#define INK_CHECK(cond, message)                                                                   \
    do {                                                                                           \
        if (!(cond)) [[unlikely]] {                                                                \
            ::ink::detail::check_failed(__FILE__, __LINE__, #cond, (message));                     \
        }                                                                                          \
    } while (false)

#ifdef NDEBUG
#define INK_ASSERT(cond) ((void)0)
#else
#define INK_ASSERT(cond) INK_CHECK(cond, "assertion failed")
#endif
