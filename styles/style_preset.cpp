#include <ink/core/log.hpp>
#include <ink/core/paths.hpp>
#include <ink/scene/style_names.hpp>
#include <ink/styles/style_preset.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

namespace ink::styles {
namespace {

using nlohmann::json;

constexpr std::array<std::string_view, 9> KNOWN_KEYS = {"name",       "description", "model",
                                                        "shades",     "dark_floor",  "bands",
                                                        "thresholds", "band_colors", "hatch_scale"};

// The default Style's thresholds and band colours describe this many bands.
constexpr int DEFAULT_PRESET_BANDS = scene::DEFAULT_BANDS;

std::string model_list() {
    std::string out;
    for (std::string_view n : scene::SHADING_MODEL_NAMES) {
        out += out.empty() ? "" : ", ";
        out += n;
    }
    return out;
}

// A JSON value as the error messages quote it (shortened).
std::string quote(const json& v) {
    std::string s = v.dump();
    if (s.size() > 40) {
        s = s.substr(0, 37) + "...";
    }
    return s;
}

// Reads one preset object; every error names the source and the key path.
class PresetReader {
  public:
    PresetReader(const json& root, std::string_view source) : m_root(root), m_source(source) {}

    Error fail(std::string_view key, std::string_view what) const {
        return error(ErrorKind::InvalidInput, fmt::format("{}: {}: {}", m_source, key, what));
    }

    Result<int> integer(const json& v, std::string_view key, int lo, int hi) const {
        if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi) {
            return fail(key,
                        fmt::format("must be an integer from {} to {}, got {}", lo, hi, quote(v)));
        }
        return static_cast<int>(v.get<long long>());
    }

    // A number in [lo, hi] (open ends where the flags say so).
    Result<float> number(const json& v, std::string_view key, float lo, float hi,
                         bool open_lo = false, bool open_hi = false) const {
        const bool numeric = v.is_number() && std::isfinite(v.get<double>());
        const double x = numeric ? v.get<double>() : 0.0;
        if (!numeric || (open_lo ? x <= lo : x < lo) || (open_hi ? x >= hi : x > hi)) {
            return fail(key,
                        fmt::format("must be a number in {}{}, {}{}, got {}", open_lo ? "(" : "[",
                                    lo, hi, open_hi ? ")" : "]", quote(v)));
        }
        return static_cast<float>(x);
    }

    Result<scene::Style> read(std::vector<std::string>* warnings) const {
        if (!m_root.is_object()) {
            return error(ErrorKind::InvalidInput,
                         fmt::format("{}: the preset must be a JSON object, got {}", m_source,
                                     quote(m_root)));
        }
        for (const auto& [key, value] : m_root.items()) {
            if (std::find(KNOWN_KEYS.begin(), KNOWN_KEYS.end(), key) == KNOWN_KEYS.end()) {
                std::string w = fmt::format("{}: unknown key '{}' (ignored)", m_source, key);
                log::warn("styles", "{}", w);
                if (warnings != nullptr) {
                    warnings->push_back(std::move(w));
                }
            }
        }
        for (const char* key : {"name", "description"}) {
            if (m_root.contains(key) && !m_root[key].is_string()) {
                return fail(key, "must be a string, got " + quote(m_root[key]));
            }
        }
        scene::Style style;
        if (!m_root.contains("model")) {
            return fail("model", "missing (one of " + model_list() + ")");
        }
        const json& model = m_root["model"];
        const auto named =
            model.is_string() ? scene::shading_model_named(model.get<std::string>()) : std::nullopt;
        if (!named) {
            return fail("model", "must be one of " + model_list() + ", got " + quote(model));
        }
        style.model = *named;
        if (m_root.contains("shades")) {
            auto v = integer(m_root["shades"], "shades", 1, scene::MAX_SHADES);
            if (!v) {
                return v.error();
            }
            style.shades = static_cast<std::uint8_t>(*v);
        }
        if (m_root.contains("dark_floor")) {
            auto v = number(m_root["dark_floor"], "dark_floor", 0.0f, 1.0f);
            if (!v) {
                return v.error();
            }
            style.dark_floor = *v;
        }
        if (m_root.contains("hatch_scale")) {
            auto v = number(m_root["hatch_scale"], "hatch_scale", 0.0f, 1000.0f, true);
            if (!v) {
                return v.error();
            }
            style.hatch_scale = *v;
        }
        INK_TRY(read_bands(style));
        return style;
    }

  private:
    Result<void> read_bands(scene::Style& style) const {
        int bands = DEFAULT_PRESET_BANDS;
        if (m_root.contains("bands")) {
            auto v = integer(m_root["bands"], "bands", 1, scene::MAX_BANDS);
            if (!v) {
                return v.error();
            }
            bands = *v;
        }
        style.bands = static_cast<std::uint8_t>(bands);
        // The Style defaults describe three bands; any other count must say what it wants.
        const bool custom = bands != DEFAULT_PRESET_BANDS;
        if (m_root.contains("thresholds")) {
            INK_TRY(read_thresholds(m_root["thresholds"], bands, style));
        } else if (custom && bands > 1) {
            return fail("thresholds", fmt::format("required when bands is {} (the defaults are "
                                                  "for {} bands)",
                                                  bands, DEFAULT_PRESET_BANDS));
        }
        if (m_root.contains("band_colors")) {
            INK_TRY(read_band_colors(m_root["band_colors"], bands, style));
        } else if (custom) {
            return fail("band_colors", fmt::format("required when bands is {} (the defaults are "
                                                   "for {} bands)",
                                                   bands, DEFAULT_PRESET_BANDS));
        }
        return {};
    }

    Result<void> read_thresholds(const json& t, int bands, scene::Style& style) const {
        const auto want = static_cast<std::size_t>(bands - 1);
        if (!t.is_array() || t.size() != want) {
            return fail("thresholds",
                        fmt::format("must be an array of bands - 1 = {} increasing numbers (the "
                                    "boundaries between bands), got {}",
                                    want, quote(t)));
        }
        style.thresholds.fill(1.0f);
        for (std::size_t i = 0; i < want; ++i) {
            const std::string key = fmt::format("thresholds[{}]", i);
            auto v = number(t[i], key, 0.0f, 1.0f, true, true);
            if (!v) {
                return v.error();
            }
            if (i > 0 && *v <= style.thresholds[i - 1]) {
                return fail(key, fmt::format("must be greater than thresholds[{}] ({}), got {}",
                                             i - 1, style.thresholds[i - 1], quote(t[i])));
            }
            style.thresholds[i] = *v;
        }
        return {};
    }

    Result<void> read_band_colors(const json& c, int bands, scene::Style& style) const {
        const auto want = static_cast<std::size_t>(bands);
        if (!c.is_array() || c.size() != want) {
            return fail("band_colors",
                        fmt::format("must be an array of bands = {} colours [r, g, b], got {}",
                                    want, quote(c)));
        }
        style.band_colors.fill(glm::vec3(1.0f));
        for (std::size_t i = 0; i < want; ++i) {
            const std::string key = fmt::format("band_colors[{}]", i);
            if (!c[i].is_array() || c[i].size() != 3) {
                return fail(key,
                            "must be a colour [r, g, b] of numbers in [0, 1], got " + quote(c[i]));
            }
            for (std::size_t k = 0; k < 3; ++k) {
                auto v = number(c[i][k], fmt::format("{}[{}]", key, k), 0.0f, 1.0f);
                if (!v) {
                    return v.error();
                }
                style.band_colors[i][static_cast<int>(k)] = *v;
            }
        }
        return {};
    }

    const json& m_root;
    std::string_view m_source;
};

} // namespace

Result<scene::Style> parse_style_preset(std::string_view json_text, std::string_view source,
                                        std::vector<std::string>* warnings) {
    // nlohmann reports syntax errors by exception; this is load-time code, never per frame.
    json root;
    try {
        root = json::parse(json_text.begin(), json_text.end());
    } catch (const json::parse_error& e) {
        std::string what = e.what();
        if (auto p = what.find("] "); what.rfind("[json.exception", 0) == 0 && p != what.npos) {
            what = what.substr(p + 2); // drop nlohmann's "[json.exception.parse_error.101]"
        }
        return error(ErrorKind::InvalidInput, fmt::format("{}: not valid JSON: {}", source, what));
    }
    return PresetReader(root, source).read(warnings);
}

Result<scene::Style> load_style_preset(const std::filesystem::path& path,
                                       std::vector<std::string>* warnings) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        return error(ErrorKind::NotFound, fmt::format("{}: no such preset file", path.string()));
    }
    std::ifstream in(path, std::ios::binary);
    if (!in.is_open()) {
        return error(ErrorKind::Io, fmt::format("{}: cannot open the file", path.string()));
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) {
        return error(ErrorKind::Io, fmt::format("{}: cannot read the file", path.string()));
    }
    return parse_style_preset(text.str(), path.string(), warnings);
}

std::filesystem::path style_preset_dir() {
    return asset_dir() / "styles";
}

std::filesystem::path style_preset_path(std::string_view name, const std::filesystem::path& dir) {
    return dir / (std::string(name) + ".json");
}

std::vector<std::string> style_preset_names(const std::filesystem::path& dir) {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
        if (entry.is_regular_file(ec) && entry.path().extension() == ".json") {
            names.push_back(entry.path().stem().string());
        }
    }
    std::sort(names.begin(), names.end());
    return names;
}

} // namespace ink::styles
