#include "inkwell_extras.hpp"

#include <ink/scene/style_names.hpp>

#include <cmath>
#include <optional>
#include <string_view>
#include <utility>

namespace ink::assets::detail {
namespace {

using scene::OutlineMethod;
using scene::ShadingModel;

// "hull", "edges" or "both" (not "none", which switches the outline off instead).
std::optional<OutlineMethod> outline_method_named(std::string_view name) {
    if (name == "hull") {
        return OutlineMethod::Hull;
    }
    if (name == "edges") {
        return OutlineMethod::Edges;
    }
    if (name == "both") {
        return OutlineMethod::Both;
    }
    return std::nullopt;
}

// Reads one key's value with a JSON path for messages; every reader records its own error.
class Reader {
  public:
    Reader(const tinygltf::Value& object, std::string path, Diagnostics& diag)
        : m_object(object), m_path(std::move(path)), m_diag(diag) {}

    [[nodiscard]] std::string at(std::string_view key) const {
        return m_path + "/" + std::string(key);
    }

    void fail(std::string_view key, std::string_view message) { m_diag.error(at(key), message); }

    std::optional<double> number(std::string_view key, double lo, double hi, bool open_lo) {
        const tinygltf::Value& v = m_object.Get(std::string(key));
        const double d = v.IsNumber() ? v.GetNumberAsDouble() : NAN;
        if (!std::isfinite(d) || d > hi || (open_lo ? d <= lo : d < lo)) {
            fail(key, "must be a number in " + std::string(open_lo ? "(" : "[") + fmt(lo) + ", " +
                          fmt(hi) + "]");
            return std::nullopt;
        }
        return d;
    }

    std::optional<int> integer(std::string_view key, int lo, int hi) {
        const tinygltf::Value& v = m_object.Get(std::string(key));
        const double d = v.IsNumber() ? v.GetNumberAsDouble() : NAN;
        if (!std::isfinite(d) || d != std::floor(d) || d < lo || d > hi) {
            fail(key, "must be an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
            return std::nullopt;
        }
        return static_cast<int>(d);
    }

    std::optional<glm::vec3> color(const tinygltf::Value& v, std::string_view key) {
        if (!v.IsArray() || v.ArrayLen() != 3) {
            fail(key, "must be [r, g, b]");
            return std::nullopt;
        }
        glm::vec3 c;
        for (int i = 0; i < 3; ++i) {
            const double d = v.Get(i).IsNumber() ? v.Get(i).GetNumberAsDouble() : NAN;
            if (!std::isfinite(d) || d < 0.0 || d > 1.0) {
                fail(key, "colour components must be numbers in [0, 1]");
                return std::nullopt;
            }
            c[i] = static_cast<float>(d);
        }
        return c;
    }

    std::optional<std::string> string(std::string_view key) {
        const tinygltf::Value& v = m_object.Get(std::string(key));
        if (!v.IsString()) {
            fail(key, "must be a string");
            return std::nullopt;
        }
        return v.Get<std::string>();
    }

  private:
    static std::string fmt(double d) {
        std::string s = std::to_string(d);
        s.erase(s.find_last_not_of('0') + 1);
        if (s.back() == '.') {
            s.pop_back();
        }
        return s;
    }

    const tinygltf::Value& m_object;
    std::string m_path;
    Diagnostics& m_diag;
};

void apply_outline(const tinygltf::Value& value, const std::string& path,
                   std::optional<scene::Outline>& outline, Diagnostics& diag) {
    scene::Outline out = outline.value_or(scene::Outline{});
    if (value.IsBool() || value.IsString()) {
        // "outline": false / "none" switches it off; true / a method name switches it on.
        const std::string method = value.IsString() ? value.Get<std::string>() : "";
        if (value.IsBool()) {
            out.enabled = value.Get<bool>();
        } else if (method == "none") {
            out.enabled = false;
        } else if (const std::optional<OutlineMethod> m = outline_method_named(method)) {
            out.enabled = true;
            out.method = *m;
        } else {
            diag.error(path, "must be false, \"none\", \"hull\", \"edges\", \"both\" or an object");
            return;
        }
        outline = out;
        return;
    }
    if (!value.IsObject()) {
        diag.error(path, "must be an object, a boolean or a method name");
        return;
    }
    Reader r(value, path, diag);
    for (const std::string& key : value.Keys()) {
        if (key == "enabled") {
            if (!value.Get(key).IsBool()) {
                r.fail(key, "must be true or false");
            } else {
                out.enabled = value.Get(key).Get<bool>();
            }
        } else if (key == "method") {
            if (auto name = r.string(key)) {
                if (const std::optional<OutlineMethod> m = outline_method_named(*name)) {
                    out.method = *m;
                } else if (*name == "none") {
                    out.enabled = false;
                } else {
                    r.fail(key, "must be \"hull\", \"edges\", \"both\" or \"none\"");
                }
            }
        } else if (key == "width") {
            if (auto w = r.number(key, 0.0, 1000.0, true)) {
                out.width = static_cast<float>(*w);
            }
        } else if (key == "unit") {
            if (auto u = r.string(key)) {
                if (*u == "pixels") {
                    out.unit = scene::OutlineUnit::Pixels;
                } else if (*u == "world") {
                    out.unit = scene::OutlineUnit::World;
                } else {
                    r.fail(key, "must be \"pixels\" or \"world\"");
                }
            }
        } else if (key == "color") {
            if (auto c = r.color(value.Get(key), key)) {
                out.color = *c;
            }
        } else {
            diag.warn(r.at(key), "unknown key ignored");
        }
    }
    outline = out;
}

} // namespace

void apply_inkwell_extras(const tinygltf::Value& extras, const std::string& extras_path,
                          std::optional<scene::Style>& style,
                          std::optional<scene::Outline>& outline, Diagnostics& diag) {
    if (!extras.IsObject() || !extras.Has("inkwell")) {
        return; // other extras (Blender's own custom properties) are not ours
    }
    const tinygltf::Value& ink = extras.Get("inkwell");
    const std::string path = extras_path + "/inkwell";
    if (!ink.IsObject()) {
        diag.error(path, "must be an object");
        return;
    }
    Reader r(ink, path, diag);
    const bool styled = [&] {
        for (const std::string& key : ink.Keys()) {
            if (key != "outline") {
                return true;
            }
        }
        return false;
    }();
    scene::Style s = style.value_or(scene::Style{});
    for (const std::string& key : ink.Keys()) {
        const tinygltf::Value& v = ink.Get(key);
        if (key == "style") {
            if (auto name = r.string(key)) {
                const std::optional<ShadingModel> model = scene::shading_model_named(*name);
                if (!model) {
                    r.fail(key,
                           "\"" + *name +
                               "\" is not plain, cel-rgb, cel-hsl, cel-bands, hatch or combined");
                } else {
                    s.model = *model;
                }
            }
        } else if (key == "shades") {
            if (auto n = r.integer(key, 1, 16)) {
                s.shades = static_cast<std::uint8_t>(*n);
            }
        } else if (key == "bands") {
            if (auto n = r.integer(key, 1, scene::MAX_BANDS)) {
                s.bands = static_cast<std::uint8_t>(*n);
            }
        } else if (key == "dark_floor") {
            if (auto d = r.number(key, 0.0, 1.0, false)) {
                s.dark_floor = static_cast<float>(*d);
            }
        } else if (key == "hatch_scale") {
            if (auto d = r.number(key, 0.0, 1.0e4, true)) {
                s.hatch_scale = static_cast<float>(*d);
            }
        } else if (key == "thresholds") {
            if (!v.IsArray() || v.ArrayLen() < 1 || v.ArrayLen() > scene::MAX_BANDS) {
                r.fail(key,
                       "must be an array of 1.." + std::to_string(scene::MAX_BANDS) + " numbers");
                continue;
            }
            double previous = 0.0;
            for (int i = 0; i < static_cast<int>(v.ArrayLen()); ++i) {
                const double d = v.Get(i).IsNumber() ? v.Get(i).GetNumberAsDouble() : NAN;
                if (!std::isfinite(d) || d < previous || d > 1.0e6) {
                    r.fail(key, "thresholds must be numbers in [0, 1e6], non-decreasing");
                    break;
                }
                s.thresholds[static_cast<std::size_t>(i)] = static_cast<float>(d);
                previous = d;
            }
        } else if (key == "band_colors") {
            if (!v.IsArray() || v.ArrayLen() < 1 || v.ArrayLen() > scene::MAX_BANDS) {
                r.fail(key, "must be an array of 1.." + std::to_string(scene::MAX_BANDS) +
                                " [r, g, b] colours");
                continue;
            }
            for (int i = 0; i < static_cast<int>(v.ArrayLen()); ++i) {
                if (auto c = r.color(v.Get(i), key)) {
                    s.band_colors[static_cast<std::size_t>(i)] = *c;
                }
            }
        } else if (key == "outline") {
            apply_outline(v, r.at(key), outline, diag);
        } else {
            diag.warn(r.at(key), "unknown key ignored");
        }
    }
    if (styled) {
        style = s;
    }
}

} // namespace ink::assets::detail
