// Tests of the style preset loader (ink/styles/style_preset.hpp): the shipped presets under
// assets/styles/, and bad files whose errors must name the file, the key and what is wrong.
#include <ink/scene/style_names.hpp>
#include <ink/styles/style_preset.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

namespace {

using namespace ink;
using scene::ShadingModel;

const std::filesystem::path SHIPPED = std::filesystem::path(INK_SOURCE_DIR) / "assets" / "styles";

// Writes `text` to a file in a per-test temporary folder and returns its path.
class PresetFiles : public ::testing::Test {
  protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_dir = std::filesystem::temp_directory_path() /
                (std::string("ink_style_preset_") + info->name());
        std::filesystem::remove_all(m_dir);
        std::filesystem::create_directories(m_dir);
    }
    void TearDown() override { std::filesystem::remove_all(m_dir); }

    std::filesystem::path write(const std::string& name, const std::string& text) {
        const auto path = m_dir / name;
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }
    // Loads `text` as a file and returns the error message ("" when it loaded).
    std::string error_of(const std::string& text) {
        auto style = styles::load_style_preset(write("bad.json", text));
        return style ? std::string() : style.error().message;
    }

    std::filesystem::path m_dir;
};

TEST(StylePreset, ShippedPresetsLoadWithoutWarningsAndCoverEveryCelModel) {
    const auto names = styles::style_preset_names(SHIPPED);
    ASSERT_FALSE(names.empty()) << "no presets in " << SHIPPED;
    std::set<ShadingModel> models;
    for (const std::string& name : names) {
        std::vector<std::string> warnings;
        auto style = styles::load_style_preset(styles::style_preset_path(name, SHIPPED), &warnings);
        ASSERT_TRUE(style) << style.error().message;
        EXPECT_TRUE(warnings.empty()) << name << ": " << warnings.front();
        models.insert(style->model);
    }
    EXPECT_TRUE(models.count(ShadingModel::CelRgb));
    EXPECT_TRUE(models.count(ShadingModel::CelHsl));
    EXPECT_TRUE(models.count(ShadingModel::CelBands));
}

TEST(StylePreset, NamedPresetsHoldTheirValues) {
    auto hsl = styles::load_style_preset(styles::style_preset_path("cel-hsl-paper", SHIPPED));
    ASSERT_TRUE(hsl) << hsl.error().message;
    EXPECT_EQ(hsl->model, ShadingModel::CelHsl);
    EXPECT_EQ(hsl->shades, 4);
    EXPECT_FLOAT_EQ(hsl->dark_floor, 0.12f);

    auto rgb = styles::load_style_preset(styles::style_preset_path("cel-rgb-4", SHIPPED));
    ASSERT_TRUE(rgb) << rgb.error().message;
    EXPECT_EQ(rgb->model, ShadingModel::CelRgb);
    EXPECT_EQ(rgb->shades, 4);

    auto toon = styles::load_style_preset(styles::style_preset_path("cel-bands-toon", SHIPPED));
    ASSERT_TRUE(toon) << toon.error().message;
    EXPECT_EQ(toon->model, ShadingModel::CelBands);
    EXPECT_EQ(toon->bands, 3);
    EXPECT_FLOAT_EQ(toon->thresholds[0], 0.3f);
    EXPECT_FLOAT_EQ(toon->thresholds[1], 0.65f);
    EXPECT_FLOAT_EQ(toon->band_colors[0].b, 0.55f);
    EXPECT_EQ(toon->band_colors[2], glm::vec3(1.0f));
}

TEST(StylePreset, ModelNamesMatchTheEnum) {
    for (int i = 0; i < scene::SHADING_MODEL_COUNT; ++i) {
        const auto model = static_cast<ShadingModel>(i);
        const std::string_view name = scene::shading_model_name(model);
        ASSERT_FALSE(name.empty());
        EXPECT_EQ(scene::shading_model_named(name), model);
    }
    EXPECT_EQ(scene::shading_model_name(ShadingModel::CelRgb), "cel-rgb");
    EXPECT_EQ(scene::shading_model_name(ShadingModel::CelHsl), "cel-hsl");
    EXPECT_EQ(scene::shading_model_name(ShadingModel::CelBands), "cel-bands");
    EXPECT_FALSE(scene::shading_model_named("cel"));
}

TEST_F(PresetFiles, MinimalPresetTakesTheStyleDefaults) {
    auto style = styles::load_style_preset(write("min.json", R"({"model": "cel-bands"})"));
    ASSERT_TRUE(style) << style.error().message;
    const scene::Style defaults;
    EXPECT_EQ(style->model, ShadingModel::CelBands);
    EXPECT_EQ(style->shades, defaults.shades);
    EXPECT_EQ(style->bands, defaults.bands);
    EXPECT_EQ(style->thresholds, defaults.thresholds);
    EXPECT_EQ(style->band_colors, defaults.band_colors);
    EXPECT_FLOAT_EQ(style->dark_floor, defaults.dark_floor);
}

TEST_F(PresetFiles, CustomBandCountNeedsItsThresholdsAndColours) {
    auto four = styles::load_style_preset(write("four.json", R"({
        "model": "cel-bands", "bands": 4, "thresholds": [0.2, 0.45, 0.7],
        "band_colors": [[0.1, 0.2, 0.3], [0.4, 0.4, 0.5], [0.8, 0.8, 0.8], [1, 1, 1]]})"));
    ASSERT_TRUE(four) << four.error().message;
    EXPECT_EQ(four->bands, 4);
    EXPECT_FLOAT_EQ(four->thresholds[2], 0.7f);
    EXPECT_FLOAT_EQ(four->thresholds[3], 1.0f) << "unused thresholds are 1";
    EXPECT_EQ(four->band_colors[0], glm::vec3(0.1f, 0.2f, 0.3f));

    auto one = styles::load_style_preset(
        write("one.json", R"({"model": "cel-bands", "bands": 1, "band_colors": [[1, 0, 0]]})"));
    ASSERT_TRUE(one) << one.error().message;
    EXPECT_EQ(one->bands, 1);

    EXPECT_NE(error_of(R"({"model": "cel-bands", "bands": 2, "band_colors": [[0,0,0],[1,1,1]]})")
                  .find("thresholds: required when bands is 2"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"model": "cel-bands", "bands": 2, "thresholds": [0.5]})")
                  .find("band_colors: required when bands is 2"),
              std::string::npos);
}

TEST_F(PresetFiles, UnknownKeysWarnAndAreIgnored) {
    std::vector<std::string> warnings;
    const auto path = write("extra.json", R"({"model": "cel-rgb", "shade": 3, "colour": 1})");
    auto style = styles::load_style_preset(path, &warnings);
    ASSERT_TRUE(style) << style.error().message;
    EXPECT_EQ(style->shades, 4) << "the misspelt key must not be read";
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_NE(warnings[0].find(path.string()), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[0].find("unknown key 'colour'"), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[1].find("unknown key 'shade'"), std::string::npos) << warnings[1];
}

TEST_F(PresetFiles, MissingFileIsNotFound) {
    auto style = styles::load_style_preset(m_dir / "nope.json");
    ASSERT_FALSE(style);
    EXPECT_EQ(style.error().kind, ErrorKind::NotFound);
    EXPECT_NE(style.error().message.find("nope.json"), std::string::npos);
}

TEST_F(PresetFiles, BadFilesNameTheFileTheKeyAndTheProblem) {
    struct Bad {
        const char* text;
        const char* expect; // a part of the message after "<file>: "
    };
    const Bad cases[] = {
        {"", "not valid JSON"},
        {"{\n  \"model\": \"cel-rgb\",\n  \"shades\": 4,\n}",
         "not valid JSON: parse error at line 4"},
        {"[1, 2]", "the preset must be a JSON object"},
        {R"({"shades": 4})", "model: missing (one of plain, cel-rgb, cel-hsl, cel-bands"},
        {R"({"model": "cel"})", "model: must be one of plain, cel-rgb"},
        {R"({"model": 3})", "model: must be one of"},
        {R"({"model": "cel-rgb", "shades": 0})", "shades: must be an integer from 1 to 16, got 0"},
        {R"({"model": "cel-rgb", "shades": 17})",
         "shades: must be an integer from 1 to 16, got 17"},
        {R"({"model": "cel-rgb", "shades": 4.5})", "shades: must be an integer"},
        {R"({"model": "cel-rgb", "shades": "four"})", "shades: must be an integer from 1 to 16, "
                                                      "got \"four\""},
        {R"({"model": "cel-hsl", "dark_floor": -0.1})", "dark_floor: must be a number in [0, 1]"},
        {R"({"model": "cel-hsl", "dark_floor": true})", "dark_floor: must be a number"},
        {R"({"model": "cel-bands", "bands": 5})", "bands: must be an integer from 1 to 4, got 5"},
        {R"({"model": "cel-bands", "thresholds": [0.3]})",
         "thresholds: must be an array of bands - 1 = 2 increasing numbers"},
        {R"({"model": "cel-bands", "thresholds": 0.3})", "thresholds: must be an array"},
        {R"({"model": "cel-bands", "thresholds": [0.6, 0.3]})",
         "thresholds[1]: must be greater than thresholds[0]"},
        {R"({"model": "cel-bands", "thresholds": [0.3, 1.0]})",
         "thresholds[1]: must be a number in (0, 1)"},
        {R"({"model": "cel-bands", "thresholds": [0.3, "x"]})", "thresholds[1]: must be a number"},
        {R"({"model": "cel-bands", "band_colors": [[0, 0, 0], [1, 1, 1]]})",
         "band_colors: must be an array of bands = 3 colours"},
        {R"({"model": "cel-bands", "band_colors": [[0, 0, 0], [1, 1], [1, 1, 1]]})",
         "band_colors[1]: must be a colour [r, g, b]"},
        {R"({"model": "cel-bands", "band_colors": [[0, 0, 0], [1, 1, 1], [1, 2, 1]]})",
         "band_colors[2][1]: must be a number in [0, 1], got 2"},
        {R"({"model": "hatch", "hatch_scale": 0})", "hatch_scale: must be a number in (0, 1000]"},
        {R"({"model": "plain", "name": 7})", "name: must be a string"},
    };
    for (const Bad& bad : cases) {
        const std::string message = error_of(bad.text);
        ASSERT_FALSE(message.empty()) << "accepted: " << bad.text;
        EXPECT_EQ(message.rfind((m_dir / "bad.json").string() + ": ", 0), 0u)
            << "the message must start with the file: " << message;
        EXPECT_NE(message.find(bad.expect), std::string::npos)
            << "for " << bad.text << "\n got: " << message << "\nwant: " << bad.expect;
    }
}

TEST(StylePreset, ParsesTextWithASourceName) {
    auto style = styles::parse_style_preset(R"({"model": "cel-hsl", "shades": 6})", "node 'Bob'");
    ASSERT_TRUE(style) << style.error().message;
    EXPECT_EQ(style->shades, 6);
    auto bad = styles::parse_style_preset(R"({"model": "cel-hsl", "shades": 0})", "node 'Bob'");
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().kind, ErrorKind::InvalidInput);
    EXPECT_EQ(bad.error().message.rfind("node 'Bob': shades:", 0), 0u) << bad.error().message;
}

} // namespace
