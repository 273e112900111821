// inkwell-tam: generates a Tonal Art Map folder (tone{T}_{SIZE}.png + tam.json).
// Exit codes: 0 done, 2 bad argument or input, 1 internal failure.
#include <ink/tam/tam.hpp>
#include <ink/tools/cli.hpp>

#include <charconv>
#include <chrono>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <unistd.h>

namespace {

constexpr const char* HELP =
    R"(inkwell-tam - Tonal Art Map generator (Praun et al. 2001, with an image pyramid)

Usage: inkwell-tam --out DIR [options]

Writes tone{T}_{SIZE}.png for every tone and level (tone0_256.png is the lightest tone at
256 px; white paper, dark ink, tileable) and tam.json (parameters, seed, target and measured
mean tone and uniformity of every image). Tone = mean ink coverage, 0 = white, 1 = full ink.

Options:
  --out DIR            output folder, created if missing (required)
  --style NAME         hatch | crosshatch | stipple | splotch (default hatch)
  --tones N            number of tones, 1..32 (default 6); targets 0.8*(t+1)/N
  --levels N           resolution levels, 1..8 with the coarsest at least 8 px (default 4);
                       level l is SIZE >> (N-1-l) px
  --size PX            side of the finest level, power of two 8..1024 (default 256)
  --candidates K       candidate strokes scored per selection (default 1000)
  --seed S             random seed, unsigned 64-bit (default 1); same seed, same bytes
  --order ORDER        forward (coarse, light first) | reverse (finest, darkest first)
                       (default forward)
  -h, --help           show this help and exit

A progress bar is drawn when stdout is a terminal; a one-line summary ends the run.
Exit status: 0 success, 2 bad argument or input, 1 internal failure.
)";

struct Args {
    ink::tam::TamParams params;
    std::string out;
    bool help = false;
};

struct ArgError {
    std::string message;
};

template <class T>
std::optional<T> parse_integer(std::string_view text) {
    T value{};
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc{} || end != text.data() + text.size() || text.empty()) {
        return std::nullopt;
    }
    return value;
}

// Parses argv; returns an error message for the first bad argument.
std::optional<ArgError> parse(int argc, char** argv, Args& args) {
    using ink::tam::parse_order;
    using ink::tam::parse_style;
    for (int i = 1; i < argc; ++i) {
        std::string_view arg = argv[i];
        if (arg == "-h" || arg == "--help") {
            args.help = true;
            return std::nullopt;
        }
        std::string_view value;
        bool has_value = false;
        if (const auto eq = arg.find('='); arg.starts_with("--") && eq != std::string_view::npos) {
            value = arg.substr(eq + 1);
            arg = arg.substr(0, eq);
            has_value = true;
        }
        auto need = [&]() -> std::optional<std::string_view> {
            if (has_value) {
                return value;
            }
            if (i + 1 >= argc) {
                return std::nullopt;
            }
            return std::string_view(argv[++i]);
        };
        // Each flag's own range here; tam::validate checks how they combine (levels vs size).
        auto int_flag = [&](int& target, double lo, double hi) -> std::optional<ArgError> {
            const auto v = need();
            if (!v) {
                return ArgError{std::string(arg) + " needs a value"};
            }
            const auto n = ink::tools::parse_number(*v, {lo, hi, true});
            if (!n) {
                return ArgError{std::string(arg) + ": " + n.error().message};
            }
            target = static_cast<int>(*n);
            return std::nullopt;
        };
        if (arg == "--out") {
            const auto v = need();
            if (!v || v->empty()) {
                return ArgError{"--out needs a folder"};
            }
            args.out = *v;
        } else if (arg == "--style") {
            const auto v = need();
            const auto s = v ? parse_style(*v) : std::nullopt;
            if (!s) {
                return ArgError{"--style must be hatch, crosshatch, stipple or splotch, got '" +
                                std::string(v.value_or("")) + "'"};
            }
            args.params.style = *s;
        } else if (arg == "--order") {
            const auto v = need();
            const auto o = v ? parse_order(*v) : std::nullopt;
            if (!o) {
                return ArgError{"--order must be forward or reverse, got '" +
                                std::string(v.value_or("")) + "'"};
            }
            args.params.order = *o;
        } else if (arg == "--tones") {
            if (auto e = int_flag(args.params.tones, 1, 32)) {
                return e;
            }
        } else if (arg == "--levels") {
            if (auto e = int_flag(args.params.levels, 1, 8)) {
                return e;
            }
        } else if (arg == "--size") {
            if (auto e = int_flag(args.params.size, 8, 1024)) {
                return e;
            }
        } else if (arg == "--candidates") {
            if (auto e = int_flag(args.params.candidates, 1, 100000)) {
                return e;
            }
        } else if (arg == "--seed") {
            const auto v = need();
            const auto n = v ? parse_integer<std::uint64_t>(*v) : std::nullopt;
            if (!n) {
                return ArgError{"--seed needs an unsigned 64-bit integer, got '" +
                                std::string(v.value_or("")) + "'"};
            }
            args.params.seed = *n;
        } else {
            return ArgError{"unknown argument '" + std::string(arg) + "' (see --help)"};
        }
    }
    if (args.out.empty()) {
        return ArgError{"--out DIR is required (see --help)"};
    }
    if (auto v = ink::tam::validate(args.params); !v) {
        return ArgError{v.error().message};
    }
    return std::nullopt;
}

// A text progress bar on stdout, redrawn only when the shown percentage changes.
class ProgressBar {
  public:
    void update(double fraction) {
        const int percent = static_cast<int>(fraction * 100.0);
        if (percent == m_shown) {
            return;
        }
        m_shown = percent;
        constexpr int WIDTH = 40;
        const int filled = percent * WIDTH / 100;
        std::string bar(static_cast<std::size_t>(filled), '#');
        bar.append(static_cast<std::size_t>(WIDTH - filled), '.');
        std::printf("\r[%s] %3d%%", bar.c_str(), percent);
        std::fflush(stdout);
    }
    void finish() const {
        if (m_shown >= 0) {
            std::printf("\r%60s\r", "");
            std::fflush(stdout);
        }
    }

  private:
    int m_shown = -1;
};

int run(int argc, char** argv) {
    Args args;
    if (auto err = parse(argc, argv, args)) {
        std::fprintf(stderr, "inkwell-tam: %s\n", err->message.c_str());
        return 2;
    }
    if (args.help) {
        std::fputs(HELP, stdout);
        return 0;
    }
    ProgressBar bar;
    if (isatty(STDOUT_FILENO) == 1) {
        args.params.progress = [&bar](double f) { bar.update(f); };
    }
    const auto start = std::chrono::steady_clock::now();
    auto tam = ink::tam::generate_tam(args.params);
    bar.finish();
    if (!tam) {
        std::fprintf(stderr, "inkwell-tam: %s\n", tam.error().message.c_str());
        return tam.error().exit_code();
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (auto saved = ink::tam::save_tam(*tam, args.out); !saved) {
        std::fprintf(stderr, "inkwell-tam: %s\n", saved.error().message.c_str());
        return saved.error().exit_code();
    }
    const auto& p = tam->params;
    std::printf("inkwell-tam: %s %s, %d tones x %d levels (%d..%d px), %zu strokes, max tone "
                "error %.4f, mean uniformity %.4f, %.2f s -> %s\n",
                std::string(ink::tam::to_string(p.style)).c_str(),
                std::string(ink::tam::to_string(p.order)).c_str(), p.tones, p.levels,
                ink::tam::level_size(p, 0), p.size, tam->strokes.size(), tam->max_tone_error(),
                tam->mean_uniformity(), seconds, args.out.c_str());
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "inkwell-tam: internal error: %s\n", e.what());
        return 1;
    }
}
