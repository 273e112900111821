// report.html: one self-contained page (inline CSS and SVG, screenshots as data: URIs).
#include "report_data.hpp"
#include "svg_charts.hpp"

#include <ink/timing/frame_summary.hpp>

#include <algorithm>
#include <filesystem>

namespace ink::capture {
namespace {

constexpr const char* CSS = R"css(
:root { --ink:#1f2328; --muted:#5b6270; --paper:#faf8f3; --card:#ffffff; --line:#e6e2d8; }
* { box-sizing: border-box; }
body { margin:0; background:var(--paper); color:var(--ink);
  font:15px/1.5 system-ui,-apple-system,"Segoe UI",Roboto,"Helvetica Neue",Arial,sans-serif; }
main { max-width:1200px; margin:0 auto; padding:40px 28px 64px; }
header { margin-bottom:28px; }
.eyebrow { margin:0; color:var(--muted); font-size:13px; letter-spacing:.08em;
  text-transform:uppercase; font-weight:600; }
h1 { margin:4px 0 6px; font-size:30px; line-height:1.2; }
h2 { margin:40px 0 6px; font-size:20px; }
.lede { margin:0; color:var(--muted); font-size:16px; }
.note { color:var(--muted); font-size:13px; margin:8px 0 0; max-width:860px; }
.card { background:var(--card); border:1px solid var(--line); border-radius:10px;
  padding:18px 20px; }
.card.table-wrap { padding:10px 8px; }
dl.facts { display:grid; grid-template-columns:repeat(auto-fill,minmax(260px,1fr));
  gap:10px 28px; margin:0; }
dl.facts div { min-width:0; }
dl.facts dt { color:var(--muted); font-size:12px; text-transform:uppercase;
  letter-spacing:.06em; }
dl.facts dd { margin:1px 0 0; font-weight:600; overflow-wrap:anywhere; }
.ok { color:#2f7d4f; } .warn { color:#b3412e; }
table { border-collapse:collapse; width:100%; font-size:13.5px; }
.table-wrap { overflow-x:auto; }
th, td { padding:7px 7px; border-bottom:1px solid var(--line); white-space:nowrap; }
thead th { font-size:12px; color:var(--muted); font-weight:600; text-align:right;
  vertical-align:bottom; }
thead tr.group th { text-align:center; text-transform:uppercase; letter-spacing:.06em;
  border-bottom:2px solid var(--line); }
th.name, td.name { text-align:left; }
td { text-align:right; font-variant-numeric:tabular-nums; }
tbody tr:nth-child(even) { background:#fbfaf7; }
td.name { font-weight:600; }
.swatch { display:inline-block; width:10px; height:10px; border-radius:50%;
  margin-right:8px; vertical-align:0; }
.charts { display:grid; grid-template-columns:repeat(auto-fill,minmax(520px,1fr)); gap:18px; }
figure { margin:0; }
figcaption { font-weight:600; margin-bottom:6px; }
figcaption span { color:var(--muted); font-weight:400; font-size:13px; margin-left:6px; }
svg { display:block; width:100%; height:auto; }
.shots { display:grid; grid-template-columns:repeat(auto-fill,minmax(260px,1fr)); gap:18px; }
.shots img { display:block; width:100%; height:auto; border-radius:6px;
  border:1px solid var(--line); background:#fff; }
.shots img.small { image-rendering:pixelated; }
.shots figcaption { margin:8px 0 0; }
pre { background:#1f2328; color:#f1efe8; padding:14px 16px; border-radius:8px;
  overflow-x:auto; font-size:13px; margin:0; }
footer { margin-top:40px; color:var(--muted); font-size:13px; }
footer h2 { color:var(--ink); }
)css";

std::string ms(double v) {
    return fixed(v, 2);
}

std::string fact(const std::string& label, const std::string& value, const std::string& cls = "") {
    return "<div><dt>" + escape(label) + "</dt><dd" +
           (cls.empty() ? std::string() : " class=\"" + cls + "\"") + ">" + escape(value) +
           "</dd></div>";
}

std::string facts(const CaptureResult& r) {
    const Options& o = r.options;
    std::string s = "<section class=\"card\"><dl class=\"facts\">";
    s += fact("Device", r.device.name + (r.device.cpu ? " (CPU rasteriser)" : ""));
    s += fact("Driver", r.device.driver);
    s += fact("Vulkan", r.device.vulkan);
    s += fact("Resolution", std::to_string(o.width) + " \u00d7 " + std::to_string(o.height));
    s += fact("Scene", r.scene.name + " \u2014 " + std::to_string(r.scene.triangles) +
                           " triangles, " + std::to_string(r.scene.objects) + " objects");
    s += fact("Frames per style", std::to_string(o.rounds) + " rounds \u00d7 " +
                                      std::to_string(o.frames) + " (warm-up " +
                                      std::to_string(o.warmup) + ", drain " +
                                      std::to_string(r.drain_frames) + " per segment)");
    const std::string path =
        !r.path.walk.empty()
            ? "walk through the level (" +
                  std::filesystem::path(r.path.walk_file).filename().string() + ", " +
                  std::to_string(static_cast<int>(r.path.walk_seconds + 0.5)) + " s)"
        : r.path.from_level ? std::string("orbit of the level camera")
                            : std::string("orbit around the scene bounds");
    s += fact("Camera", path + ", seed " + std::to_string(o.seed));
    s += fact("Date (UTC)", r.date_utc);
    s += fact("malloc tuning", r.malloc_tuned ? "on" : "off");
    s += fact("Pipelines created while measuring", std::to_string(r.pipelines_during),
              r.pipelines_during == 0 ? "ok" : "warn");
    s += fact("GPU timestamps", r.device.timestamps ? "available" : "not supported");
    s += "</dl></section>";
    return s;
}

std::string summary_table(const CaptureResult& r, const std::vector<StyleStats>& stats,
                          bool have_ratio) {
    const std::size_t gpu_cols = r.passes.size() + (r.passes.empty() ? 0 : 1);
    std::string s = "<div class=\"card table-wrap\"><table><thead><tr class=\"group\">"
                    "<th></th><th colspan=\"8\">CPU frame time (ms)</th>";
    if (gpu_cols > 0) {
        s += "<th colspan=\"" + std::to_string(gpu_cols) + "\">GPU median (ms)</th>";
    }
    const bool outlined = std::any_of(stats.begin(), stats.end(), [](const StyleStats& st) {
        return st.outline_ratio.has_value();
    });
    if (have_ratio) {
        s += "<th colspan=\"2\">Relative to plain</th>";
    }
    if (outlined) {
        s += "<th colspan=\"2\">Relative to no outline</th>";
    }
    s += "<th colspan=\"2\">Scene pass</th></tr><tr><th class=\"name\">Style</th><th>Frames</th>"
         "<th>Median</th><th>Mean</th><th>p95</th><th>p99</th><th>Min</th><th>Max</th>"
         "<th>FPS</th>";
    for (const std::string& p : r.passes) {
        s += "<th>" + escape(p) + "</th>";
    }
    if (!r.passes.empty()) {
        s += "<th>total</th>";
    }
    for (const bool shown : {have_ratio, outlined}) {
        s += shown ? "<th>Median</th><th>Min\u2013max</th>" : "";
    }
    s += "<th>Draws</th><th>Binds</th></tr></thead><tbody>";
    auto counts = [](const CountRange& c) {
        return c.min == c.max ? std::to_string(c.min)
                              : std::to_string(c.min) + "\u2013" + std::to_string(c.max);
    };
    for (std::size_t i = 0; i < stats.size(); ++i) {
        const StyleStats& st = stats[i];
        s += "<tr><td class=\"name\"><span class=\"swatch\" style=\"background:" + style_color(i) +
             "\"></span>" + escape(st.name) + "</td>";
        s += "<td>" + std::to_string(st.cpu.frames) + "</td><td><strong>" + ms(st.cpu.median_ms) +
             "</strong></td><td>" + ms(st.cpu.mean_ms) + "</td><td>" + ms(st.cpu.p95_ms) +
             "</td><td>" + ms(st.cpu.p99_ms) + "</td><td>" + ms(st.cpu.min_ms) + "</td><td>" +
             ms(st.cpu.max_ms) + "</td><td>" + fixed(st.cpu.fps, 1) + "</td>";
        for (std::size_t p = 0; p < r.passes.size(); ++p) {
            s += "<td>" + (st.gpu[p] ? ms(st.gpu[p]->median_ms) : std::string("n/a")) + "</td>";
        }
        if (!r.passes.empty()) {
            s += "<td>" + (st.gpu_total ? ms(st.gpu_total->median_ms) : std::string("n/a")) +
                 "</td>";
        }
        const auto ratio_cells = [](const std::optional<RatioSummary>& ratio) {
            return ratio ? "<td><strong>\u00d7" + fixed(ratio->median, 3) + "</strong></td><td>" +
                               fixed(ratio->min, 3) + "\u2013" + fixed(ratio->max, 3) + "</td>"
                         : std::string("<td>n/a</td><td>n/a</td>");
        };
        if (have_ratio) {
            s += ratio_cells(st.ratio);
        }
        if (outlined) {
            s += ratio_cells(st.outline_ratio);
        }
        s += "<td>" + counts(st.draws) + "</td><td>" + counts(st.pipeline_binds) + "</td></tr>";
    }
    s += "</tbody></table></div>";
    return s;
}

std::string frame_charts(const CaptureResult& r, const std::vector<StyleStats>& stats) {
    double y_max = 0.0;
    for (const StyleStats& st : stats) {
        y_max = std::max(y_max, st.cpu.max_ms);
    }
    std::string s = "<div class=\"charts\">";
    for (std::size_t i = 0; i < stats.size(); ++i) {
        std::vector<Series> series(static_cast<std::size_t>(std::max(r.options.rounds, 0)));
        for (std::size_t k = 0; k < series.size(); ++k) {
            series[k].label = "round " + std::to_string(k + 1);
        }
        for (const FrameRecord& f : r.frames) {
            if (f.style == i && f.round < series.size()) {
                series[f.round].y_ms.push_back(timing::ns_to_ms(f.cpu_ns));
            }
        }
        s += "<figure class=\"card\"><figcaption><span class=\"swatch\" style=\"background:" +
             style_color(i) + "\"></span>" + escape(stats[i].name) + "<span>p95 " +
             ms(stats[i].cpu.p95_ms) + " ms \u00b7 max " + ms(stats[i].cpu.max_ms) +
             " ms</span></figcaption>" +
             frame_time_chart(series, stats[i].cpu.median_ms, y_max, style_color(i)) + "</figure>";
    }
    s += "</div>";
    return s;
}

std::string screenshots(const CaptureResult& r, const std::vector<StyleStats>& stats,
                        const std::vector<std::string>& images) {
    std::string s = "<div class=\"shots\">";
    for (std::size_t i = 0; i < stats.size(); ++i) {
        const gpu::HostImage& shot = r.screenshots[i];
        const bool small = shot.width < 400;
        s += "<figure><img" + std::string(small ? " class=\"small\"" : "") + " width=\"" +
             std::to_string(shot.width) + "\" height=\"" + std::to_string(shot.height) +
             "\" alt=\"" + escape(stats[i].name) + "\" src=\"data:image/png;base64," +
             (i < images.size() ? base64(images[i]) : std::string()) +
             "\"><figcaption><span class=\"swatch\" style=\"background:" + style_color(i) +
             "\"></span>" + escape(stats[i].name) + "<span>" + ms(stats[i].cpu.median_ms) +
             " ms median</span></figcaption></figure>";
    }
    s += "</div>";
    return s;
}

} // namespace

std::string report_html(const CaptureResult& r, const std::vector<StyleStats>& stats,
                        const std::vector<std::string>& images) {
    const Options& o = r.options;
    const bool have_ratio = baseline_index(r).has_value();
    std::string s = "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
                    "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
                    "<title>Inkwell capture \u2014 " +
                    escape(r.scene.name) + "</title><style>" + CSS + "</style></head><body><main>";
    s += "<header><p class=\"eyebrow\">inkwell-capture \u00b7 per-style performance</p><h1>" +
         escape(r.scene.name) + "</h1><p class=\"lede\">" + std::to_string(r.styles.size()) +
         " styles, " + std::to_string(o.rounds) + " interleaved rounds of " +
         std::to_string(o.frames) + " frames each, at " + std::to_string(o.width) + "\u00d7" +
         std::to_string(o.height) + " on " + escape(r.device.name) + "</p></header>";
    s += facts(r);

    s += "<h2>Summary</h2>" + summary_table(r, stats, have_ratio);
    s += "<p class=\"note\">CPU frame time is the time from one frame's start to the next "
         "(frames tile the timeline), over every measured frame of every round. Percentiles are "
         "nearest-rank (always an observed frame); FPS is frames divided by their elapsed "
         "time. GPU times are per pass from timestamp queries, over the frames whose results "
         "arrived. Draws and binds count the scene pass only.</p>";

    s += "<h2>Cost relative to plain</h2>";
    if (have_ratio) {
        std::vector<RatioBar> bars;
        for (std::size_t i = 0; i < stats.size(); ++i) {
            if (stats[i].ratio) {
                bars.push_back({stats[i].name, style_color(i), stats[i].ratio->median,
                                stats[i].ratio->min, stats[i].ratio->max});
            }
        }
        s += "<div class=\"card\">" + ratio_chart(bars) + "</div>";
        s += "<p class=\"note\">Each round measures every style once, in turn, so a noisy "
             "machine slows all of them alike. A style's ratio in a round is its median frame "
             "time divided by plain's median in the same round; the bar is the median of those "
             "ratios and the whiskers their range.</p>";
    } else {
        s += "<p class=\"note\">plain was not among the captured styles, so there are no "
             "ratios. Add <code>plain</code> to <code>--styles</code> to get them.</p>";
    }

    s += "<h2>Frame times</h2><p class=\"note\">Every measured frame, one line per round; the "
         "dashed line is the median over all rounds. The y axes share one scale.</p>";
    s += frame_charts(r, stats);

    s += "<h2>Screenshots</h2><p class=\"note\">Frame " + std::to_string(SCREENSHOT_FRAME) +
         " of the camera path, identical for every style.</p>";
    s += screenshots(r, stats, images);

    s += "<footer><h2>Command</h2><pre><code>" + escape(r.command_line) +
         "</code></pre><p>Written by inkwell-capture on " + escape(r.date_utc) +
         ". The numbers are also in report.json and, frame by frame, in report.csv.</p>"
         "</footer></main></body></html>\n";
    return s;
}

} // namespace ink::capture
