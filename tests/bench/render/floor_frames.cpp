// floor-frames: the floor's mesh case drawn by Inkwell for a fixed number of frames, printing one
// CSV row like the floor's (label,case,w,h,frames,median_ms,min_ms,mean_ms). Under callgrind
// (`valgrind --tool=callgrind --instr-atstart=no`) only the measured frames are counted, as the
// floor's floor_cg build does, so instruction counts of the two compare frame for frame.
//   floor-frames [--w 1280] [--h 720] [--style plain] [--outline none] [--frames 60] [--warmup 10]
// scripts/bench-floor runs it beside the floor and prints the ratios.
#include "bench_floor.hpp"

#include <ink/core/malloc_tuning.hpp>
#include <ink/styles/outline.hpp>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define INK_CG_START()                                                                             \
    do {                                                                                           \
        CALLGRIND_ZERO_STATS;                                                                      \
        CALLGRIND_START_INSTRUMENTATION;                                                           \
    } while (false)
#define INK_CG_STOP()                                                                              \
    do {                                                                                           \
        CALLGRIND_STOP_INSTRUMENTATION;                                                            \
        CALLGRIND_DUMP_STATS_AT("inkwell");                                                        \
    } while (false)
#else
#define INK_CG_START() (void)0
#define INK_CG_STOP() (void)0
#endif

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <optional>
#include <string>
#include <vector>

namespace {

constexpr const char* USAGE =
    "usage: floor-frames [--w 1..16384] [--h 1..16384] [--style NAME] "
    "[--outline none|hull|edges|both] [--frames 1..100000] [--warmup 0..100000]\n"
    "Draws the floor's mesh case (6 UV spheres, one directional light) through the App and\n"
    "prints label,case,w,h,frames,median_ms,min_ms,mean_ms,cpu_ms_per_frame. --outline gives\n"
    "every sphere a 2 px black outline (default none, as the floor draws), to measure it.\n";

// A whole decimal number in [lo, hi], or nothing (the caller reports the flag).
bool parse_int(const std::string& text, long lo, long hi, long& out) {
    long v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc{} || end != text.data() + text.size() || v < lo || v > hi) {
        return false;
    }
    out = v;
    return true;
}

} // namespace

int main(int argc, char** argv) {
    ink::tune_malloc();
    std::uint32_t w = 1280;
    std::uint32_t h = 720;
    int frames = 60;
    int warmup = 10;
    std::string style = "plain";
    std::string outline_name = "none";
    std::optional<ink::scene::Outline> outline;
    for (int i = 1; i < argc; i += 2) {
        const std::string a = argv[i];
        if (a == "-h" || a == "--help") {
            std::fputs(USAGE, stdout);
            return 0;
        }
        if (i + 1 >= argc) {
            std::fprintf(stderr, "floor-frames: %s needs a value\n%s", a.c_str(), USAGE);
            return 2;
        }
        const std::string v = argv[i + 1];
        long n = 0;
        bool ok = true;
        if (a == "--w" || a == "--h") {
            ok = parse_int(v, 1, 16384, n);
            (a == "--w" ? w : h) = static_cast<std::uint32_t>(n);
        } else if (a == "--frames") {
            ok = parse_int(v, 1, 100000, n);
            frames = static_cast<int>(n);
        } else if (a == "--warmup") {
            ok = parse_int(v, 0, 100000, n);
            warmup = static_cast<int>(n);
        } else if (a == "--style") {
            style = v;
        } else if (a == "--outline") {
            std::optional<ink::scene::OutlineMethod> method;
            ok = ink::styles::parse_outline_method(v, method);
            outline_name = v;
            outline.reset();
            if (method) {
                outline = ink::scene::Outline{};
                outline->method = *method;
            }
        } else {
            std::fprintf(stderr, "floor-frames: unknown option %s\n%s", a.c_str(), USAGE);
            return 2;
        }
        if (!ok) {
            std::fprintf(stderr, "floor-frames: %s %s: not a valid value\n%s", a.c_str(), v.c_str(),
                         USAGE);
            return 2;
        }
    }
    auto app = ink::bench::make_floor_app(w, h, style, outline);
    if (!app) {
        std::fprintf(stderr, "floor-frames: %s\n", app.error().message.c_str());
        return 1;
    }
    for (int i = 0; i < warmup; ++i) {
        if (!ink::bench::floor_frame(**app)) {
            return 1;
        }
    }
    std::vector<double> ms;
    const auto cpu_now = [] {
        timespec ts{};
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
        return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) / 1e6;
    };
    const double cpu0 = cpu_now();
    INK_CG_START();
    for (int i = 0; i < frames; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        if (!ink::bench::floor_frame(**app)) {
            return 1;
        }
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
    }
    INK_CG_STOP();
    const double cpu_ms = (cpu_now() - cpu0) / static_cast<double>(frames);
    std::vector<double> s = ms;
    std::sort(s.begin(), s.end());
    double mean = 0;
    for (double v : ms) {
        mean += v;
    }
    mean /= static_cast<double>(ms.size());
    const double median =
        s.size() % 2 != 0 ? s[s.size() / 2] : 0.5 * (s[s.size() / 2 - 1] + s[s.size() / 2]);
    std::printf("label,case,w,h,frames,median_ms,min_ms,mean_ms,cpu_ms_per_frame\n");
    const std::string label = outline ? style + "+" + outline_name : style;
    std::printf("inkwell,%s,%u,%u,%d,%.3f,%.3f,%.3f,%.3f\n", label.c_str(), w, h, frames, median,
                s.front(), mean, cpu_ms);
    return 0;
}
