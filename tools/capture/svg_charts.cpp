#include "svg_charts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ink::capture {
namespace {

constexpr const char* AXIS = "#8a8f98";
constexpr const char* GRID = "#e6e2d8";
constexpr const char* TEXT = "#3d4350";
constexpr const char* FONT = "font-family=\"system-ui,-apple-system,'Segoe UI',Roboto,"
                             "'Helvetica Neue',Arial,sans-serif\"";

std::string num(double v) {
    return fixed(v, 1);
}

// Tick label: as few decimals as the step needs.
std::string tick_label(double v, double step) {
    const int decimals = step >= 1.0 ? 0 : step >= 0.1 ? 1 : step >= 0.01 ? 2 : 3;
    return fixed(v, decimals);
}

} // namespace

std::string escape(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        case '\'':
            out += "&#39;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

std::string fixed(double value, int decimals) {
    if (!std::isfinite(value)) {
        return "n/a";
    }
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.*f", decimals, value);
    return buf;
}

std::string style_color(std::size_t index) {
    static constexpr const char* PALETTE[] = {"#4c5b75", "#c8553d", "#2a7f8e", "#d9a33a",
                                              "#6a8d4e", "#8a5a9e", "#b5656f", "#3f7cc0"};
    return PALETTE[index % (sizeof(PALETTE) / sizeof(PALETTE[0]))];
}

std::vector<double> nice_ticks(double max, int target) {
    if (!(max > 0.0) || !std::isfinite(max)) {
        max = 1.0;
    }
    const double rough = max / std::max(target, 1);
    const double power = std::pow(10.0, std::floor(std::log10(rough)));
    double step = power;
    for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
        step = m * power;
        if (step >= rough) {
            break;
        }
    }
    std::vector<double> ticks;
    for (int i = 0;; ++i) {
        const double v = step * i;
        ticks.push_back(v);
        if (v >= max * (1.0 - 1e-9)) {
            break;
        }
    }
    return ticks;
}

std::string frame_time_chart(const std::vector<Series>& series, double median_ms, double y_max_ms,
                             const std::string& color) {
    constexpr double W = 560;
    constexpr double H = 250;
    constexpr double L = 58; // margins: room for tick labels and axis titles
    constexpr double R = 14;
    constexpr double T = 30;
    constexpr double B = 46;
    std::size_t n = 1;
    for (const Series& s : series) {
        n = std::max(n, s.y_ms.size());
    }
    const std::vector<double> yt = nice_ticks(y_max_ms);
    const double y_top = yt.back();
    const std::vector<double> xt = nice_ticks(static_cast<double>(n > 1 ? n - 1 : 1), 6);
    const double x_right = static_cast<double>(n > 1 ? n - 1 : 1);
    auto px = [&](double frame) { return L + frame / x_right * (W - L - R); };
    auto py = [&](double ms) { return H - B - std::min(ms, y_top) / y_top * (H - T - B); };

    std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " + num(W) + " " +
                    num(H) + "\" role=\"img\" " + FONT + " font-size=\"11\">";
    // Grid and y ticks.
    for (const double v : yt) {
        s += "<line x1=\"" + num(L) + "\" x2=\"" + num(W - R) + "\" y1=\"" + num(py(v)) +
             "\" y2=\"" + num(py(v)) + "\" stroke=\"" + GRID + "\"/>";
        s += "<text x=\"" + num(L - 6) + "\" y=\"" + num(py(v) + 4) +
             "\" text-anchor=\"end\" fill=\"" + TEXT + "\">" +
             tick_label(v, yt.size() > 1 ? yt[1] : 1.0) + "</text>";
    }
    // x ticks (frame indices), only those inside the frames drawn.
    for (const double v : xt) {
        if (v > x_right + 1e-9) {
            continue;
        }
        s += "<line x1=\"" + num(px(v)) + "\" x2=\"" + num(px(v)) + "\" y1=\"" + num(H - B) +
             "\" y2=\"" + num(H - B + 4) + "\" stroke=\"" + AXIS + "\"/>";
        s += "<text x=\"" + num(px(v)) + "\" y=\"" + num(H - B + 16) +
             "\" text-anchor=\"middle\" fill=\"" + TEXT + "\">" + fixed(v, 0) + "</text>";
    }
    s += "<line x1=\"" + num(L) + "\" x2=\"" + num(W - R) + "\" y1=\"" + num(H - B) + "\" y2=\"" +
         num(H - B) + "\" stroke=\"" + AXIS + "\"/>";
    s += "<line x1=\"" + num(L) + "\" x2=\"" + num(L) + "\" y1=\"" + num(T) + "\" y2=\"" +
         num(H - B) + "\" stroke=\"" + AXIS + "\"/>";
    // Axis titles.
    s += "<text x=\"" + num((L + W - R) / 2) + "\" y=\"" + num(H - 8) +
         "\" text-anchor=\"middle\" fill=\"" + TEXT + "\">frame on the camera path</text>";
    s += "<text transform=\"translate(14 " + num((T + H - B) / 2) +
         ") rotate(-90)\" text-anchor=\"middle\" fill=\"" + TEXT + "\">CPU frame time (ms)</text>";
    // Lines: one per round, later rounds lighter.
    for (std::size_t r = 0; r < series.size(); ++r) {
        const double opacity = std::max(0.35, 1.0 - 0.25 * static_cast<double>(r));
        std::string points;
        for (std::size_t i = 0; i < series[r].y_ms.size(); ++i) {
            points += num(px(static_cast<double>(i))) + "," + num(py(series[r].y_ms[i])) + " ";
        }
        s += "<polyline fill=\"none\" stroke=\"" + color + "\" stroke-opacity=\"" +
             fixed(opacity, 2) + "\" stroke-width=\"1.6\" stroke-linejoin=\"round\" points=\"" +
             points + "\"/>";
        if (series[r].y_ms.size() <= 60) {
            for (std::size_t i = 0; i < series[r].y_ms.size(); ++i) {
                s += "<circle cx=\"" + num(px(static_cast<double>(i))) + "\" cy=\"" +
                     num(py(series[r].y_ms[i])) + "\" r=\"2.4\" fill=\"" + color +
                     "\" fill-opacity=\"" + fixed(opacity, 2) + "\"/>";
            }
        }
        // Legend, top right.
        const double lx = W - R - 86.0 * static_cast<double>(series.size() - r);
        s += "<line x1=\"" + num(lx) + "\" x2=\"" + num(lx + 18) +
             "\" y1=\"14\" y2=\"14\" stroke=\"" + color + "\" stroke-opacity=\"" +
             fixed(opacity, 2) + "\" stroke-width=\"2.5\"/>";
        s += "<text x=\"" + num(lx + 23) + "\" y=\"18\" fill=\"" + TEXT + "\">" +
             escape(series[r].label) + "</text>";
    }
    // Median, dashed, labelled at the left end of the plot.
    if (std::isfinite(median_ms) && median_ms > 0.0) {
        s += "<line x1=\"" + num(L) + "\" x2=\"" + num(W - R) + "\" y1=\"" + num(py(median_ms)) +
             "\" y2=\"" + num(py(median_ms)) +
             "\" stroke=\"#1f2328\" stroke-dasharray=\"5 4\" stroke-width=\"1\"/>";
        s += "<text x=\"" + num(L + 6) + "\" y=\"" + num(std::max(py(median_ms) - 5, T + 10)) +
             "\" fill=\"#1f2328\" font-weight=\"600\" stroke=\"#fff\" stroke-width=\"3\" "
             "paint-order=\"stroke\">median " +
             fixed(median_ms, 2) + " ms</text>";
    }
    s += "</svg>";
    return s;
}

std::string ratio_chart(const std::vector<RatioBar>& bars) {
    constexpr double W = 900;
    constexpr double L = 120;
    constexpr double R = 70;
    constexpr double T = 16;
    constexpr double ROW = 34;
    constexpr double B = 52;
    const double H = T + ROW * static_cast<double>(bars.size()) + B;
    double top = 1.2;
    for (const RatioBar& b : bars) {
        if (std::isfinite(b.max)) {
            top = std::max(top, b.max * 1.08);
        }
    }
    const std::vector<double> xt = nice_ticks(top, 6);
    const double x_right = xt.back();
    auto px = [&](double v) { return L + std::clamp(v, 0.0, x_right) / x_right * (W - L - R); };
    const double plot_bottom = T + ROW * static_cast<double>(bars.size());

    std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " + num(W) + " " +
                    num(H) + "\" role=\"img\" " + FONT + " font-size=\"12\">";
    for (const double v : xt) {
        s += "<line x1=\"" + num(px(v)) + "\" x2=\"" + num(px(v)) + "\" y1=\"" + num(T) +
             "\" y2=\"" + num(plot_bottom) + "\" stroke=\"" + GRID + "\"/>";
        s += "<text x=\"" + num(px(v)) + "\" y=\"" + num(plot_bottom + 16) +
             "\" text-anchor=\"middle\" fill=\"" + TEXT + "\">\u00d7" +
             tick_label(v, xt.size() > 1 ? xt[1] : 1.0) + "</text>";
    }
    for (std::size_t i = 0; i < bars.size(); ++i) {
        const RatioBar& b = bars[i];
        const double y = T + ROW * static_cast<double>(i);
        const double mid = y + ROW / 2;
        s += "<text x=\"" + num(L - 10) + "\" y=\"" + num(mid + 4) +
             "\" text-anchor=\"end\" fill=\"#1f2328\" font-weight=\"600\">" + escape(b.name) +
             "</text>";
        s += "<rect x=\"" + num(L) + "\" y=\"" + num(y + 7) + "\" width=\"" +
             num(px(b.median) - L) + "\" height=\"" + num(ROW - 14) + "\" rx=\"3\" fill=\"" +
             b.color + "\"/>";
        // Whisker: min to max over the rounds, with end caps.
        s += "<line x1=\"" + num(px(b.min)) + "\" x2=\"" + num(px(b.max)) + "\" y1=\"" + num(mid) +
             "\" y2=\"" + num(mid) + "\" stroke=\"#1f2328\" stroke-width=\"1.5\"/>";
        for (const double v : {b.min, b.max}) {
            s += "<line x1=\"" + num(px(v)) + "\" x2=\"" + num(px(v)) + "\" y1=\"" + num(mid - 6) +
                 "\" y2=\"" + num(mid + 6) + "\" stroke=\"#1f2328\" stroke-width=\"1.5\"/>";
        }
        s += "<text x=\"" + num(px(b.max) + 8) + "\" y=\"" + num(mid + 4) + "\" fill=\"" + TEXT +
             "\">\u00d7" + fixed(b.median, 2) + "</text>";
    }
    // Reference: plain = 1.
    s += "<line x1=\"" + num(px(1.0)) + "\" x2=\"" + num(px(1.0)) + "\" y1=\"" + num(T - 6) +
         "\" y2=\"" + num(plot_bottom) +
         "\" stroke=\"#1f2328\" stroke-dasharray=\"4 3\" stroke-width=\"1\"/>";
    s += "<line x1=\"" + num(L) + "\" x2=\"" + num(W - R) + "\" y1=\"" + num(plot_bottom) +
         "\" y2=\"" + num(plot_bottom) + "\" stroke=\"" + AXIS + "\"/>";
    s += "<text x=\"" + num((L + W - R) / 2) + "\" y=\"" + num(H - 10) +
         "\" text-anchor=\"middle\" fill=\"" + TEXT +
         "\">median CPU frame time relative to plain (bar: median of per-round ratios; "
         "whiskers: min\u2013max over rounds)</text>";
    s += "</svg>";
    return s;
}

} // namespace ink::capture
