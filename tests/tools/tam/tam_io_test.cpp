// Saving, loading and the committed default TAMs under assets/tams/.
#include "tam_checks.hpp"

#include <ink/tam/tam.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace ink::tam {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(INK_BINARY_DIR) / "test-tam" / name;
    fs::remove_all(dir);
    return dir;
}

std::string slurp(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

TamParams small() {
    TamParams p;
    p.tones = 3;
    p.levels = 2;
    p.size = 64;
    p.candidates = 100;
    p.seed = 3;
    return p;
}

const Tam& small_tam() {
    static const Tam tam = generate_tam(small()).value();
    return tam;
}

TEST(TamIo, SaveWritesNamedPngsAndJsonThatLoadBack) {
    const fs::path dir = scratch("roundtrip");
    ASSERT_TRUE(save_tam(small_tam(), dir).ok());
    for (int size : {32, 64}) {
        for (int t = 0; t < 3; ++t) {
            EXPECT_TRUE(fs::exists(
                dir / ("tone" + std::to_string(t) + "_" + std::to_string(size) + ".png")));
        }
    }
    const auto doc = nlohmann::json::parse(slurp(dir / "tam.json"));
    EXPECT_EQ(doc["seed"], 3);
    EXPECT_EQ(doc["images"].size(), 6u);
    EXPECT_TRUE(doc["images"][0].contains("uniformity"));
    EXPECT_TRUE(doc["uniformity"].contains("mean"));

    auto loaded = load_tam(dir);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(loaded->params.tones, 3);
    EXPECT_EQ(loaded->params.levels, 2);
    EXPECT_EQ(loaded->params.seed, 3u);
    ASSERT_EQ(loaded->images.size(), small_tam().images.size());
    for (std::size_t i = 0; i < loaded->images.size(); ++i) {
        EXPECT_EQ(loaded->images[i].pixels, small_tam().images[i].pixels);
        EXPECT_NEAR(loaded->images[i].measured, small_tam().images[i].measured, 1e-9);
        EXPECT_EQ(loaded->images[i].strokes, small_tam().images[i].strokes);
    }
}

TEST(TamIo, SameSeedGivesByteIdenticalFiles) {
    const fs::path a = scratch("det-a");
    const fs::path b = scratch("det-b");
    ASSERT_TRUE(save_tam(small_tam(), a).ok());
    ASSERT_TRUE(save_tam(generate_tam(small()).value(), b).ok());
    int files = 0;
    for (const auto& entry : fs::directory_iterator(a)) {
        EXPECT_EQ(slurp(entry.path()), slurp(b / entry.path().filename()))
            << entry.path().filename();
        ++files;
    }
    EXPECT_EQ(files, 7);
}

TEST(TamIo, LoadErrorsNameTheFileAndPlace) {
    auto missing = load_tam(scratch("nowhere"));
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().kind, ErrorKind::NotFound);

    const fs::path dir = scratch("broken");
    ASSERT_TRUE(save_tam(small_tam(), dir).ok());
    const std::string good = slurp(dir / "tam.json");
    auto write_json = [&](const std::string& text) {
        std::ofstream(dir / "tam.json", std::ios::binary | std::ios::trunc) << text;
    };
    auto expect_error = [&](const std::string& needle) {
        auto r = load_tam(dir);
        ASSERT_FALSE(r.ok()) << needle;
        EXPECT_NE(r.error().message.find(needle), std::string::npos) << r.error().message;
        EXPECT_NE(r.error().message.find("tam.json"), std::string::npos) << r.error().message;
    };

    write_json("{ not json");
    expect_error("not a JSON object");

    auto doc = nlohmann::json::parse(good);
    doc["format"] = "something";
    write_json(doc.dump());
    expect_error("/format");

    doc = nlohmann::json::parse(good);
    doc["images"][2].erase("file");
    write_json(doc.dump());
    expect_error("/images/2/file: missing");

    doc = nlohmann::json::parse(good);
    doc["images"][1]["measured"] = 0.9;
    write_json(doc.dump());
    expect_error("/images/1/measured");

    doc = nlohmann::json::parse(good);
    doc["tones"] = 4;
    write_json(doc.dump());
    expect_error("/images");

    // A PNG of the wrong size is refused with its own name.
    write_json(good);
    ASSERT_TRUE(
        write_png(dir / "tone1_64.png", GreyImage{32, 32, std::vector<std::uint8_t>(1024)}).ok());
    auto wrong = load_tam(dir);
    ASSERT_FALSE(wrong.ok());
    EXPECT_NE(wrong.error().message.find("tone1_64.png: expected 64x64"), std::string::npos)
        << wrong.error().message;
    fs::remove(dir / "tone1_64.png");
    auto gone = load_tam(dir);
    ASSERT_FALSE(gone.ok());
    EXPECT_EQ(gone.error().kind, ErrorKind::NotFound);
}

TEST(TamIo, GridPlacesTonesAcrossAndLevelsDown) {
    const GreyImage grid = compose_grid(small_tam(), 4);
    EXPECT_EQ(grid.width, 3 * 64 + 4 * 4);
    EXPECT_EQ(grid.height, 32 + 64 + 3 * 4);
    // Top-left pixel of tone 2 at level 1 (64 px).
    const int x = 4 + 2 * (64 + 4);
    const int y = 4 + 32 + 4;
    EXPECT_EQ(grid.pixels[static_cast<std::size_t>(y * grid.width + x)],
              small_tam().image(2, 1).pixels[0]);
}

} // namespace
} // namespace ink::tam
