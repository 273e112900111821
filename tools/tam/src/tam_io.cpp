// tam.json + tone{T}_{SIZE}.png: writing, loading and validating a TAM folder.
#include <ink/core/check.hpp>
#include <ink/core/paths.hpp>
#include <ink/tam/tam.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

namespace ink::tam {
namespace {

using nlohmann::json;

constexpr const char* FORMAT = "inkwell-tam";
constexpr int VERSION = 1;

double rounded(double v) {
    return std::round(v * 1.0e6) / 1.0e6;
}

Error bad_json(const std::filesystem::path& file, const std::string& where,
               const std::string& what) {
    return ink::error(ErrorKind::InvalidInput, file.string() + ": " + where + ": " + what);
}

// Reads an integer member; error messages carry the JSON path.
Result<int> get_int(const json& obj, const char* key, const std::string& path,
                    const std::filesystem::path& file) {
    const auto it = obj.find(key);
    if (it == obj.end()) {
        return bad_json(file, path + "/" + key, "missing");
    }
    if (!it->is_number_integer()) {
        return bad_json(file, path + "/" + key, "expected an integer");
    }
    return it->get<int>();
}

Result<double> get_number(const json& obj, const char* key, const std::string& path,
                          const std::filesystem::path& file) {
    const auto it = obj.find(key);
    if (it == obj.end()) {
        return bad_json(file, path + "/" + key, "missing");
    }
    if (!it->is_number()) {
        return bad_json(file, path + "/" + key, "expected a number");
    }
    return it->get<double>();
}

Result<std::string> get_string(const json& obj, const char* key, const std::string& path,
                               const std::filesystem::path& file) {
    const auto it = obj.find(key);
    if (it == obj.end()) {
        return bad_json(file, path + "/" + key, "missing");
    }
    if (!it->is_string()) {
        return bad_json(file, path + "/" + key, "expected a string");
    }
    return it->get<std::string>();
}

} // namespace

const TamImage& Tam::image(int tone, int level) const {
    INK_CHECK(tone >= 0 && tone < params.tones && level >= 0 && level < params.levels,
              "TAM image index out of range");
    return images[static_cast<std::size_t>(level * params.tones + tone)];
}

double Tam::max_tone_error() const {
    double e = 0.0;
    for (const auto& img : images) {
        e = std::max(e, std::abs(img.measured - img.target));
    }
    return e;
}

double Tam::mean_uniformity() const {
    double sum = 0.0;
    for (const auto& img : images) {
        sum += img.uniformity;
    }
    return images.empty() ? 0.0 : sum / static_cast<double>(images.size());
}

std::string image_file_name(int tone, int size) {
    return "tone" + std::to_string(tone) + "_" + std::to_string(size) + ".png";
}

Result<void> save_tam(const Tam& tam, const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) {
        return ink::error(ErrorKind::Io, dir.string() + ": cannot create folder: " + ec.message());
    }
    const TamParams& p = tam.params;
    json doc;
    doc["format"] = FORMAT;
    doc["version"] = VERSION;
    doc["tone_convention"] = "mean ink coverage: 0 = white paper, 1 = full ink";
    doc["style"] = std::string(to_string(p.style));
    doc["order"] = std::string(to_string(p.order));
    doc["tones"] = p.tones;
    doc["levels"] = p.levels;
    doc["size"] = p.size;
    doc["candidates"] = p.candidates;
    doc["seed"] = p.seed;
    doc["pyramid"] = p.pyramid;
    doc["overlap_penalty"] = p.overlap_penalty;
    json sizes = json::array();
    for (int l = 0; l < p.levels; ++l) {
        sizes.push_back(level_size(p, l));
    }
    doc["level_sizes"] = sizes;
    json targets = json::array();
    for (double t : p.targets) {
        targets.push_back(rounded(t));
    }
    doc["targets"] = targets;
    json images = json::array();
    double worst = 0.0;
    for (const TamImage& img : tam.images) {
        const std::string file = image_file_name(img.tone, img.size);
        INK_TRY(write_png(dir / file, GreyImage{img.size, img.size, img.pixels}));
        images.push_back({{"tone", img.tone},
                          {"level", img.level},
                          {"size", img.size},
                          {"file", file},
                          {"target", rounded(img.target)},
                          {"measured", rounded(img.measured)},
                          {"uniformity", rounded(img.uniformity)},
                          {"strokes", img.strokes}});
        worst = std::max(worst, img.uniformity);
    }
    doc["images"] = images;
    doc["uniformity"] = {
        {"definition", "standard deviation of mean tone over an 8x8 grid of blocks"},
        {"mean", rounded(tam.mean_uniformity())},
        {"max", rounded(worst)}};
    doc["max_tone_error"] = rounded(tam.max_tone_error());
    doc["strokes"] = tam.strokes.size();
    std::ofstream out(dir / "tam.json", std::ios::binary | std::ios::trunc);
    out << doc.dump(2) << '\n';
    out.close();
    if (!out) {
        return ink::error(ErrorKind::Io, (dir / "tam.json").string() + ": cannot write");
    }
    return {};
}

Result<Tam> load_tam(const std::filesystem::path& dir) {
    const std::filesystem::path file = dir / "tam.json";
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) {
        return ink::error(ErrorKind::NotFound, dir.string() + ": no such TAM folder");
    }
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        return ink::error(ErrorKind::NotFound, file.string() + ": missing");
    }
    std::stringstream text;
    text << in.rdbuf();
    json doc = json::parse(text.str(), nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) {
        return ink::error(ErrorKind::InvalidInput, file.string() + ": not a JSON object");
    }
    auto format = get_string(doc, "format", "", file);
    if (!format) {
        return format.error();
    }
    if (*format != FORMAT) {
        return bad_json(file, "/format", "expected \"inkwell-tam\", got \"" + *format + "\"");
    }
    auto version = get_int(doc, "version", "", file);
    if (!version) {
        return version.error();
    }
    if (*version != VERSION) {
        return bad_json(file, "/version", "unsupported version " + std::to_string(*version));
    }
    Tam tam;
    TamParams& p = tam.params;
    auto style = get_string(doc, "style", "", file);
    auto order = get_string(doc, "order", "", file);
    auto tones = get_int(doc, "tones", "", file);
    auto levels = get_int(doc, "levels", "", file);
    auto size = get_int(doc, "size", "", file);
    auto candidates = get_int(doc, "candidates", "", file);
    for (const Error* e :
         {style.ok() ? nullptr : &style.error(), order.ok() ? nullptr : &order.error(),
          tones.ok() ? nullptr : &tones.error(), levels.ok() ? nullptr : &levels.error(),
          size.ok() ? nullptr : &size.error(), candidates.ok() ? nullptr : &candidates.error()}) {
        if (e != nullptr) {
            return *e;
        }
    }
    const auto parsed_style = parse_style(*style);
    if (!parsed_style) {
        return bad_json(file, "/style", "unknown style \"" + *style + "\"");
    }
    const auto parsed_order = parse_order(*order);
    if (!parsed_order) {
        return bad_json(file, "/order", "unknown order \"" + *order + "\"");
    }
    p.style = *parsed_style;
    p.order = *parsed_order;
    p.tones = *tones;
    p.levels = *levels;
    p.size = *size;
    p.candidates = *candidates;
    if (const auto it = doc.find("seed"); it != doc.end() && it->is_number_unsigned()) {
        p.seed = it->get<std::uint64_t>();
    }
    if (const auto it = doc.find("pyramid"); it != doc.end() && it->is_boolean()) {
        p.pyramid = it->get<bool>();
    }
    if (const auto it = doc.find("overlap_penalty"); it != doc.end() && it->is_number()) {
        p.overlap_penalty = it->get<double>();
    }
    if (auto v = validate(p); !v) {
        return ink::error(ErrorKind::InvalidInput, file.string() + ": " + v.error().message);
    }
    const auto images = doc.find("images");
    if (images == doc.end() || !images->is_array()) {
        return bad_json(file, "/images", "missing or not an array");
    }
    const auto expected = static_cast<std::size_t>(p.tones * p.levels);
    if (images->size() != expected) {
        return bad_json(file, "/images",
                        "expected " + std::to_string(expected) +
                            " images (tones x levels), found " + std::to_string(images->size()));
    }
    tam.images.resize(expected);
    std::vector<bool> seen(expected, false);
    p.targets.assign(static_cast<std::size_t>(p.tones), 0.0);
    for (std::size_t i = 0; i < images->size(); ++i) {
        const json& entry = (*images)[i];
        const std::string path = "/images/" + std::to_string(i);
        if (!entry.is_object()) {
            return bad_json(file, path, "expected an object");
        }
        auto tone = get_int(entry, "tone", path, file);
        auto level = get_int(entry, "level", path, file);
        auto name = get_string(entry, "file", path, file);
        auto target = get_number(entry, "target", path, file);
        auto measured = get_number(entry, "measured", path, file);
        if (!tone || !level || !name || !target || !measured) {
            return !tone     ? tone.error()
                   : !level  ? level.error()
                   : !name   ? name.error()
                   : !target ? target.error()
                             : measured.error();
        }
        if (*tone < 0 || *tone >= p.tones || *level < 0 || *level >= p.levels) {
            return bad_json(file, path, "tone or level out of range");
        }
        const auto slot = static_cast<std::size_t>(*level * p.tones + *tone);
        if (seen[slot]) {
            return bad_json(file, path,
                            "duplicate image for tone " + std::to_string(*tone) + " level " +
                                std::to_string(*level));
        }
        seen[slot] = true;
        auto grey = read_png(dir / *name);
        if (!grey) {
            return grey.error();
        }
        const int side = level_size(p, *level);
        if (grey->width != side || grey->height != side) {
            return ink::error(ErrorKind::InvalidInput,
                              (dir / *name).string() + ": expected " + std::to_string(side) + "x" +
                                  std::to_string(side) + " for level " + std::to_string(*level) +
                                  ", found " + std::to_string(grey->width) + "x" +
                                  std::to_string(grey->height));
        }
        TamImage& img = tam.images[slot];
        img.tone = *tone;
        img.level = *level;
        img.size = side;
        img.pixels = std::move(grey->pixels);
        img.target = *target;
        img.measured = mean_tone(img.pixels);
        img.uniformity = block_uniformity(img.pixels, side);
        if (const auto it = entry.find("strokes"); it != entry.end() && it->is_number_integer()) {
            img.strokes = it->get<int>();
        }
        p.targets[static_cast<std::size_t>(*tone)] = *target;
        // The shader trusts the recorded tones; a PNG edited after generation is refused.
        if (std::abs(img.measured - *measured) > 1.0e-4) {
            return bad_json(file, path + "/measured",
                            "records " + std::to_string(*measured) + " but " + *name +
                                " measures " + std::to_string(img.measured));
        }
    }
    return tam;
}

std::filesystem::path default_tam_dir(Style style) {
    return asset_dir() / "tams" / std::string(to_string(style));
}

Result<Tam> load_default_tam(Style style) {
    return load_tam(default_tam_dir(style));
}

GreyImage compose_grid(const Tam& tam, int gap) {
    const TamParams& p = tam.params;
    const int cell = p.size;
    GreyImage grid;
    grid.width = p.tones * cell + (p.tones + 1) * gap;
    int height = gap;
    for (int l = 0; l < p.levels; ++l) {
        height += level_size(p, l) + gap;
    }
    grid.height = height;
    grid.pixels.assign(static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(height),
                       160);
    int y0 = gap;
    for (int l = 0; l < p.levels; ++l) {
        const int side = level_size(p, l);
        for (int t = 0; t < p.tones; ++t) {
            const TamImage& img = tam.image(t, l);
            const int x0 = gap + t * (cell + gap);
            for (int y = 0; y < side; ++y) {
                for (int x = 0; x < side; ++x) {
                    grid.pixels[static_cast<std::size_t>((y0 + y) * grid.width + x0 + x)] =
                        img.pixels[static_cast<std::size_t>(y * side + x)];
                }
            }
        }
        y0 += side + gap;
    }
    return grid;
}

} // namespace ink::tam
