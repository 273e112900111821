// report.json and report.csv.
#include "report_data.hpp"

#include <ink/timing/export.hpp>

#include <cinttypes>
#include <cstdio>

namespace ink::capture {
namespace {

using json = nlohmann::ordered_json;

// The figures docs/capture.md promises for a set of durations, in ms; null when empty.
json figures(const timing::FrameSummary& s) {
    if (s.frames == 0) {
        return nullptr;
    }
    return json{{"frames", s.frames},    {"min", s.min_ms},       {"mean", s.mean_ms},
                {"median", s.median_ms}, {"p95", s.p95_ms},       {"p99", s.p99_ms},
                {"max", s.max_ms},       {"stddev", s.stddev_ms}, {"elapsed_ms", s.elapsed_ms}};
}

json figures(const std::optional<timing::FrameSummary>& s) {
    return s ? figures(*s) : json(nullptr);
}

// The camera path: the walk (script, length, offset) or the orbit (centre, radius, height).
json camera_json(const CameraPath& p) {
    if (p.still) {
        return {{"path", "scene"}, {"screenshot_frame", SCREENSHOT_FRAME}};
    }
    if (!p.walk.empty()) {
        return {{"path", "walk"},
                {"walk_file", p.walk_file},
                {"walk_seconds", p.walk_seconds},
                {"walk_steps", p.walk.size()},
                {"offset_steps", p.walk_offset},
                {"period_frames", p.period},
                {"screenshot_frame", SCREENSHOT_FRAME}};
    }
    return {{"path", "orbit"},
            {"from_level", p.from_level},
            {"target", {p.target.x, p.target.y, p.target.z}},
            {"radius", p.radius},
            {"height", p.height},
            {"phase_rad", p.phase},
            {"period_frames", p.period},
            {"screenshot_frame", SCREENSHOT_FRAME}};
}

json range(const CountRange& r) {
    return json{{"min", r.min}, {"max", r.max}};
}

} // namespace

std::string screenshot_name(const std::string& style) {
    std::string safe = style;
    for (char& c : safe) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.';
        c = ok ? c : '_';
    }
    return "screenshot-" + safe + ".png";
}

std::string format_ms(std::int64_t ns) {
    char buf[48];
    const std::int64_t whole = ns / 1000000;
    const std::int64_t frac = ns % 1000000;
    std::snprintf(buf, sizeof(buf), "%s%" PRId64 ".%06" PRId64, ns < 0 ? "-" : "",
                  whole < 0 ? -whole : whole, frac < 0 ? -frac : frac);
    return buf;
}

json report_json(const CaptureResult& r, const std::vector<StyleStats>& stats) {
    const auto base = baseline_index(r);
    json styles = json::array();
    for (std::size_t s = 0; s < stats.size(); ++s) {
        const StyleStats& st = stats[s];
        json gpu = json::object();
        for (std::size_t p = 0; p < r.passes.size(); ++p) {
            gpu[r.passes[p]] = figures(st.gpu[p]);
        }
        gpu["total"] = figures(st.gpu_total);
        json rounds = json::array();
        for (std::size_t i = 0; i < st.round_median_ns.size(); ++i) {
            json round{{"round", i}, {"median_ms", timing::ns_to_ms(st.round_median_ns[i])}};
            if (base) {
                const std::int64_t plain = stats[*base].round_median_ns[i];
                round["ratio_to_plain"] = s == *base ? json(1.0)
                                          : plain > 0
                                              ? json(static_cast<double>(st.round_median_ns[i]) /
                                                     static_cast<double>(plain))
                                              : json(nullptr);
            }
            if (const auto own = no_outline_index(r, s)) {
                const std::int64_t without = stats[*own].round_median_ns[i];
                round["ratio_to_no_outline"] =
                    without > 0 ? json(static_cast<double>(st.round_median_ns[i]) /
                                       static_cast<double>(without))
                                : json(nullptr);
            }
            rounds.push_back(std::move(round));
        }
        const auto summary = [](const std::optional<RatioSummary>& ratio) {
            return ratio ? json{{"median", ratio->median},
                                {"min", ratio->min},
                                {"max", ratio->max},
                                {"rounds", ratio->rounds.size()}}
                         : json(nullptr);
        };
        styles.push_back({
            {"name", st.name},
            {"frames", st.cpu.frames},
            {"cpu_ms", figures(st.cpu)},
            {"fps", st.cpu.elapsed_ns > 0 ? json(st.cpu.fps) : json(nullptr)},
            {"gpu_frames", st.gpu_frames},
            {"gpu_ms", std::move(gpu)},
            {"draws", range(st.draws)},
            {"pipeline_binds", range(st.pipeline_binds)},
            {"rounds", std::move(rounds)},
            {"ratio_to_plain", summary(st.ratio)},
            {"ratio_to_no_outline", summary(st.outline_ratio)},
            {"screenshot", screenshot_name(st.name)},
        });
    }
    const Options& o = r.options;
    json doc{
        {"inkwell_capture", REPORT_SCHEMA},
        {"date", r.date_utc},
        {"command_line", r.command_line},
        {"device",
         {{"name", r.device.name},
          {"driver", r.device.driver},
          {"vulkan", r.device.vulkan},
          {"cpu", r.device.cpu},
          {"timestamps", r.device.timestamps}}},
        {"malloc_tuning", r.malloc_tuned},
        {"validation", o.validate},
        {"resolution", {{"width", o.width}, {"height", o.height}}},
        {"scene",
         {{"file", r.scene.file},
          {"name", r.scene.name},
          {"triangles", r.scene.triangles},
          {"objects", r.scene.objects}}},
        {"settings",
         {{"frames", o.frames},
          {"warmup", o.warmup},
          {"rounds", o.rounds},
          {"drain_frames", r.drain_frames},
          {"seed", o.seed},
          {"styles", r.styles},
          {"outlines", o.outline},
          {"outline_width", o.outline_width},
          {"outline_color", o.outline_color},
          {"edges", o.edges}}},
        {"camera", camera_json(r.path)},
        {"pipelines",
         {{"at_start", r.pipelines_at_start}, {"created_during_measurement", r.pipelines_during}}},
        {"frames_rendered", r.frames_rendered},
        {"gpu_passes", r.passes},
        {"baseline", base ? json(BASELINE_STYLE) : json(nullptr)},
        {"styles", std::move(styles)},
        {"files",
         {{"csv", "report.csv"}, {"html", "report.html"}, {"contact_sheet", "contact-sheet.png"}}},
    };
    if (!base) {
        doc["baseline_note"] = "plain was not among the captured styles: no ratios";
    }
    return doc;
}

std::string report_csv(const CaptureResult& r) {
    std::string out = "style,round,frame,cpu_ms";
    for (const std::string& p : r.passes) {
        out += ",gpu_" + p + "_ms";
    }
    out += ",draws,pipeline_binds\n";
    for (const FrameRecord& f : r.frames) {
        // Style names are [a-z0-9-+] in practice; quote anyway if one ever holds a comma.
        const std::string& name = r.styles[f.style];
        out += name.find_first_of(",\"") == std::string::npos ? name : "\"" + name + "\"";
        out += "," + std::to_string(f.round) + "," + std::to_string(f.frame) + "," +
               format_ms(f.cpu_ns);
        for (std::size_t p = 0; p < r.passes.size(); ++p) {
            out += ",";
            if (f.gpu_valid && p < f.gpu_ns.size()) {
                out += format_ms(f.gpu_ns[p]);
            }
        }
        out += "," + std::to_string(f.draws) + "," + std::to_string(f.pipeline_binds) + "\n";
    }
    return out;
}

std::string base64(const std::string& bytes) {
    static constexpr char ALPHABET[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const std::uint32_t v = static_cast<std::uint8_t>(bytes[i]) << 16 |
                                static_cast<std::uint8_t>(bytes[i + 1]) << 8 |
                                static_cast<std::uint8_t>(bytes[i + 2]);
        out += ALPHABET[(v >> 18) & 63];
        out += ALPHABET[(v >> 12) & 63];
        out += ALPHABET[(v >> 6) & 63];
        out += ALPHABET[v & 63];
    }
    if (i < bytes.size()) {
        std::uint32_t v = static_cast<std::uint8_t>(bytes[i]) << 16;
        if (i + 1 < bytes.size()) {
            v |= static_cast<std::uint8_t>(bytes[i + 1]) << 8;
        }
        out += ALPHABET[(v >> 18) & 63];
        out += ALPHABET[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? ALPHABET[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

} // namespace ink::capture
