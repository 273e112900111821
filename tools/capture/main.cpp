// inkwell-capture: renders the same scene along the same camera path once per style, headless,
// in interleaved rounds, and writes a report (JSON, CSV, HTML, screenshots, contact sheet).
// See docs/capture.md.
#include "capture_run.hpp"
#include "report_data.hpp"
#include "report_folder.hpp"

#include <ink/core/log.hpp>
#include <ink/render/style_library.hpp>
#include <ink/styles/builtin.hpp>
#include <ink/styles/outline.hpp>
#include <ink/tools/cli.hpp>
#include <ink/tools/image_file.hpp>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <set>
#include <string>
#include <vector>

namespace {

constexpr const char* TOOL = "inkwell-capture";

std::atomic<bool> g_stop{false}; // set by SIGINT / SIGTERM; the run ends after the frame

extern "C" void on_signal(int /*signal*/) {
    g_stop.store(true);
}

// Registered style names, the same registration the App gets.
std::vector<std::string> registered_styles() {
    ink::render::StyleLibrary library;
    (void)ink::styles::add_builtin_styles(library);
    return library.names();
}

std::string join(const std::vector<std::string>& names, const char* sep) {
    std::string s;
    for (const std::string& n : names) {
        s += (s.empty() ? "" : sep) + n;
    }
    return s;
}

// "all" or a comma list of registered names, each once; the error is the one line to print.
ink::Result<std::vector<std::string>> parse_styles(const std::string& list) {
    const std::vector<std::string> known = registered_styles();
    if (list == "all") {
        return known;
    }
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t comma = std::min(list.find(',', start), list.size());
        std::string name = list.substr(start, comma - start);
        name.erase(0, name.find_first_not_of(" \t"));
        name.erase(name.find_last_not_of(" \t") + 1);
        if (name.empty()) {
            return ink::error(ink::ErrorKind::InvalidInput,
                              "--styles " + list + ": empty style name");
        }
        if (name != ink::capture::LEVEL_SEGMENT &&
            std::find(known.begin(), known.end(), name) == known.end()) {
            return ink::error(ink::ErrorKind::InvalidInput, "--styles: unknown style '" + name +
                                                                "' (all|level|" + join(known, "|") +
                                                                ")");
        }
        if (std::find(out.begin(), out.end(), name) != out.end()) {
            return ink::error(ink::ErrorKind::InvalidInput,
                              "--styles: '" + name + "' is listed twice");
        }
        out.push_back(name);
        start = comma + 1;
    }
    return out;
}

std::string iso8601_utc_now() {
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&now, &tm);
    char buf[32];
    std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

// argv as a shell would need it typed again (single quotes where needed).
std::string command_line(int argc, char** argv) {
    std::string out;
    for (int i = 0; i < argc; ++i) {
        std::string a = argv[i];
        const bool plain =
            !a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyz"
                                              "ABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                              "0123456789_./=:,+-@%") == std::string::npos;
        if (!plain) {
            std::string q = "'";
            for (const char c : a) {
                q += c == '\'' ? std::string("'\\''") : std::string(1, c);
            }
            a = q + "'";
        }
        out += (i == 0 ? "" : " ") + a;
    }
    return out;
}

int run(const ink::capture::Options& opt, int argc, char** argv) {
    // The tool reports for itself (progress, one-line errors); framework info lines would only
    // interleave with them. Warnings (level keys, validation) still show; INK_LOG_LEVEL wins.
    if (std::getenv("INK_LOG_LEVEL") == nullptr) {
        ink::log::set_level(ink::log::Level::Warn);
    }
    auto styles = parse_styles(opt.styles);
    if (!styles) {
        return ink::tools::fail(TOOL, styles.error().message);
    }
    if (auto outlines = ink::capture::parse_outline_list(opt.outline); !outlines) {
        return ink::tools::fail(TOOL, outlines.error().message);
    }
    if (auto color = ink::styles::parse_hex_color(opt.outline_color); !color) {
        return ink::tools::fail(TOOL, "--outline-color " + opt.outline_color + ": " +
                                          color.error().message);
    }
    const std::string scene =
        opt.scene.empty() ? ink::capture::default_scene().string() : opt.scene;
    if (!std::ifstream(scene)) {
        return ink::tools::fail(TOOL, "--scene " + scene + ": cannot read the level file");
    }
    auto folder = ink::capture::ReportFolder::open(opt.out);
    if (!folder) {
        return ink::tools::fail(TOOL, folder.error().message);
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);

    ink::capture::Progress progress(TOOL);
    auto result = ink::capture::run_capture(opt, *styles, progress, g_stop, [](ink::app::App& app) {
        app.add_plugin(ink::styles::BuiltinStyles{});
    });
    progress.finish();
    if (g_stop.load()) {
        return ink::tools::fail(TOOL, "interrupted; no report written", 130);
    }
    if (!result) {
        return ink::tools::fail(TOOL, result.error().message, result.error().exit_code());
    }
    result->command_line = command_line(argc, argv);
    result->date_utc = iso8601_utc_now();
    if (auto written = ink::capture::write_report(*folder, *result); !written) {
        return ink::tools::fail(TOOL, written.error().message, 1);
    }
    std::printf("%s\n", (folder->dir() / "report.html").c_str());
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    ink::capture::Options opt;
    CLI::App app{"Headless per-style performance capture: renders the same scene along the same "
                 "camera path once per style, in interleaved rounds, and writes report.json, "
                 "report.csv, report.html, a screenshot per style and contact-sheet.png into "
                 "--out DIR. Prints the path of report.html.",
                 TOOL};
    app.add_option("--scene", opt.scene,
                   "scene: a level (.json) or glTF 2.0 (.gltf, .glb) (default: " +
                       ink::capture::default_scene().string() + ")");
    app.add_option("--walk", opt.walk,
                   "camera path: an input script walked through a glTF level from its spawn "
                   "point (default: <level>.walk beside the level when there is one), or 'orbit'");
    app.add_option("--camera", opt.camera,
                   "orbit: the capture moves its own camera (the walk when the level has one, "
                   "else an orbit); scene: the scene's own active camera, kept still (an "
                   "authored view)")
        ->check(CLI::IsMember({"orbit", "scene"}))
        ->capture_default_str();
    app.add_option("--styles", opt.styles,
                   "'all' or a comma-separated list of: " + join(registered_styles(), ", ") +
                       ", level (each object's own style and outline, as the scene gives them; "
                       "--outline does not apply)")
        ->capture_default_str();
    app.add_option("--frames", opt.frames, "measured frames per style and round")
        ->check(ink::tools::number_in({1, 1000000, true}))
        ->capture_default_str();
    app.add_option("--warmup", opt.warmup, "unrecorded frames before each measured segment")
        ->check(ink::tools::number_in({0, 1000000, true}))
        ->capture_default_str();
    app.add_option("--rounds", opt.rounds, "rounds; each measures every style once, in turn")
        ->check(ink::tools::number_in({1, 10000, true}))
        ->capture_default_str();
    ink::tools::add_size_options(app, opt.width, opt.height, "render");
    ink::tools::add_device_option(app, opt.device);
    app.add_option("--seed", opt.seed,
                   "where on the camera path frame 0 lies (same seed, same frames)")
        ->check(ink::tools::number_in({0, 4294967295.0, true}))
        ->capture_default_str();
    app.add_option("--outline", opt.outline,
                   "outlines every style is measured with: a comma list of none, hull, edges, "
                   "both (e.g. none,hull,edges,both); a segment with one is named style+method")
        ->capture_default_str();
    app.add_option("--outline-width", opt.outline_width, "outline width in pixels")
        ->check(ink::tools::number_in({0.01, 1000}))
        ->capture_default_str();
    app.add_option("--outline-color", opt.outline_color, "outline colour RRGGBB")
        ->capture_default_str();
    app.add_option("--edges", opt.edges,
                   "how edges are found: depth-normal (depth and normal targets) or colour "
                   "(Sobel on the colour image)")
        ->check(CLI::IsMember({"depth-normal", "colour"}))
        ->capture_default_str();
    ink::tools::add_validate_flag(app, opt.validate);
    app.add_option("--out", opt.out, "report folder (created when missing)")->required();
    if (auto code = ink::tools::parse_cli(app, argc, argv)) {
        return *code;
    }
    return run(opt, argc, argv);
}
