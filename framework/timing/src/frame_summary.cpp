#include <ink/core/check.hpp>
#include <ink/timing/frame_summary.hpp>

#include <cmath>
#include <limits>

namespace ink::timing {

std::uint64_t nearest_rank(std::uint64_t n, double p) {
    INK_CHECK(n > 0, "nearest_rank: no values");
    INK_CHECK(p >= 0.0 && p <= 100.0, "nearest_rank: percentile outside [0, 100]");
    // p in units of 1e-4 percent, so ceil(p / 100 * n) is integer arithmetic: 0.99 * 100 is not
    // exactly 99 in binary floating point, and a one-ulp error would move the rank.
    constexpr std::uint64_t SCALE = 1'000'000; // 100 percent
    const auto parts = static_cast<std::uint64_t>(std::llround(p * 10'000.0));
    INK_CHECK(n <= std::numeric_limits<std::uint64_t>::max() / SCALE,
              "nearest_rank: too many values");
    const std::uint64_t rank = (parts * n + SCALE - 1) / SCALE;
    return rank == 0 ? 1 : (rank > n ? n : rank);
}

std::int64_t ms_to_ns(double ms) {
    INK_CHECK(std::isfinite(ms) && ms >= 0.0 && ms < 9.2e12, "ms_to_ns: out of range");
    return std::llround(ms * 1e6);
}

double fps_of(std::uint64_t frames, std::int64_t elapsed_ns) {
    if (elapsed_ns <= 0) {
        return 0.0;
    }
    return static_cast<double>(frames) * 1e9 / static_cast<double>(elapsed_ns);
}

} // namespace ink::timing
