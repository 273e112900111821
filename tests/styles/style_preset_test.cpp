// Tests of style presets (StyleLibrary::load_preset with the built-in styles): the shipped
// presets under assets/styles/, and bad files whose errors must name the file, the JSON pointer
// of the key and what is wrong. Presets go through the one style parser levels and glTF extras
// use (tests/styles/style_parser_test.cpp checks that they agree).
#include <ink/ecs/world.hpp>
#include <ink/render/style_library.hpp>
#include <ink/styles/builtin.hpp>
#include <ink/styles/cel_params.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

namespace {

using namespace ink;
using styles::CelParams;

const std::filesystem::path SHIPPED = std::filesystem::path(INK_SOURCE_DIR) / "assets" / "styles";

// The built-in styles, and a world to apply parsed presets to.
class Presets : public ::testing::Test {
  protected:
    void SetUp() override {
        ASSERT_TRUE(styles::add_builtin_styles(m_styles));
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
        auto style = m_styles.load_preset(write("bad.json", text));
        return style ? std::string() : style.error().message;
    }
    // The style name and cel parameters a preset gives an entity.
    std::pair<std::string, CelParams> applied(const render::StyleValue& value) {
        const ecs::Entity e = m_world.create();
        value.apply(m_world, e);
        const CelParams* p = m_world.try_get<CelParams>(e);
        return {std::string(m_styles.name_of(m_world.get<scene::Style>(e).id)),
                p != nullptr ? *p : CelParams{}};
    }

    render::StyleLibrary m_styles;
    ecs::World m_world;
    std::filesystem::path m_dir;
};

TEST_F(Presets, ShippedPresetsLoadWithoutWarningsAndCoverEveryCelModel) {
    const auto names = render::style_preset_names(SHIPPED);
    ASSERT_FALSE(names.empty()) << "no presets in " << SHIPPED;
    std::set<std::string> models;
    for (const std::string& name : names) {
        std::vector<std::string> warnings;
        auto style = m_styles.load_preset(render::style_preset_path(name, SHIPPED), &warnings);
        ASSERT_TRUE(style) << style.error().message;
        EXPECT_TRUE(warnings.empty()) << name << ": " << warnings.front();
        models.insert(applied(*style).first);
    }
    EXPECT_TRUE(models.count("cel-rgb"));
    EXPECT_TRUE(models.count("cel-hsl"));
    EXPECT_TRUE(models.count("cel-bands"));
}

TEST_F(Presets, NamedPresetsHoldTheirValues) {
    auto hsl = m_styles.load_preset(render::style_preset_path("cel-hsl-paper", SHIPPED));
    ASSERT_TRUE(hsl) << hsl.error().message;
    auto [hsl_name, hsl_params] = applied(*hsl);
    EXPECT_EQ(hsl_name, "cel-hsl");
    EXPECT_EQ(hsl_params.shades, 4);
    EXPECT_FLOAT_EQ(hsl_params.dark_floor, 0.12f);

    auto rgb = m_styles.load_preset(render::style_preset_path("cel-rgb-4", SHIPPED));
    ASSERT_TRUE(rgb) << rgb.error().message;
    EXPECT_EQ(applied(*rgb).first, "cel-rgb");
    EXPECT_EQ(applied(*rgb).second.shades, 4);

    auto toon = m_styles.load_preset(render::style_preset_path("cel-bands-toon", SHIPPED));
    ASSERT_TRUE(toon) << toon.error().message;
    auto [name, p] = applied(*toon);
    EXPECT_EQ(name, "cel-bands");
    EXPECT_EQ(p.bands, 3);
    EXPECT_FLOAT_EQ(p.thresholds[0], 0.3f);
    EXPECT_FLOAT_EQ(p.thresholds[1], 0.65f);
    EXPECT_FLOAT_EQ(p.band_colors[0].b, 0.55f);
    EXPECT_EQ(p.band_colors[2], glm::vec3(1.0f));
}

TEST_F(Presets, MinimalPresetTakesTheDefaults) {
    auto style = m_styles.load_preset(write("min.json", R"({"style": "cel-bands"})"));
    ASSERT_TRUE(style) << style.error().message;
    const CelParams defaults;
    auto [name, p] = applied(*style);
    EXPECT_EQ(name, "cel-bands");
    EXPECT_EQ(p.shades, defaults.shades);
    EXPECT_EQ(p.bands, defaults.bands);
    EXPECT_EQ(p.thresholds, defaults.thresholds);
    EXPECT_EQ(p.band_colors, defaults.band_colors);
    EXPECT_FLOAT_EQ(p.dark_floor, defaults.dark_floor);
}

TEST_F(Presets, CustomBandCountNeedsItsThresholdsAndColours) {
    auto four = m_styles.load_preset(write("four.json", R"({
        "style": "cel-bands", "bands": 4, "thresholds": [0.2, 0.45, 0.7],
        "band_colors": [[0.1, 0.2, 0.3], [0.4, 0.4, 0.5], [0.8, 0.8, 0.8], [1, 1, 1]]})"));
    ASSERT_TRUE(four) << four.error().message;
    auto [name, p] = applied(*four);
    EXPECT_EQ(p.bands, 4);
    EXPECT_FLOAT_EQ(p.thresholds[2], 0.7f);
    EXPECT_FLOAT_EQ(p.thresholds[3], 1.0f) << "unused thresholds are 1";
    EXPECT_EQ(p.band_colors[0], glm::vec3(0.1f, 0.2f, 0.3f));

    auto one = m_styles.load_preset(
        write("one.json", R"({"style": "cel-bands", "bands": 1, "band_colors": [[1, 0, 0]]})"));
    ASSERT_TRUE(one) << one.error().message;
    EXPECT_EQ(applied(*one).second.bands, 1);

    EXPECT_NE(error_of(R"({"style": "cel-bands", "bands": 2, "band_colors": [[0,0,0],[1,1,1]]})")
                  .find("/thresholds: required when bands is 2"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"style": "cel-bands", "bands": 2, "thresholds": [0.5]})")
                  .find("/band_colors: required when bands is 2"),
              std::string::npos);
}

TEST_F(Presets, UnknownKeysWarnAndAreIgnored) {
    std::vector<std::string> warnings;
    const auto path = write("extra.json", R"({"style": "cel-rgb", "shade": 3, "colour": 1})");
    auto style = m_styles.load_preset(path, &warnings);
    ASSERT_TRUE(style) << style.error().message;
    EXPECT_EQ(applied(*style).second.shades, 4) << "the misspelt key must not be read";
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_NE(warnings[0].find(path.string()), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[0].find("/colour: unknown key"), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[1].find("/shade: unknown key"), std::string::npos) << warnings[1];
}

TEST_F(Presets, MissingFileIsNotFound) {
    auto style = m_styles.load_preset(m_dir / "nope.json");
    ASSERT_FALSE(style);
    EXPECT_EQ(style.error().kind, ErrorKind::NotFound);
    EXPECT_NE(style.error().message.find("nope.json"), std::string::npos);
}

TEST_F(Presets, BadFilesNameTheFileTheKeyAndTheProblem) {
    struct Bad {
        const char* text;
        const char* expect; // a part of the message after "<file>: "
    };
    const Bad cases[] = {
        {"", "not valid JSON"},
        {"{\n  \"style\": \"cel-rgb\",\n  \"shades\": 4,\n}",
         "not valid JSON: parse error at line 4"},
        {"[1, 2]", "/: must be an object"},
        {R"({"shades": 4})", "/style: missing (one of plain, cel-rgb, cel-hsl, cel-bands"},
        {R"({"model": "cel-rgb"})", "/model: is called \"style\" now"},
        {R"({"style": "cel"})",
         "/style: unknown style \"cel\" (registered: plain, cel-rgb, cel-hsl, cel-bands"},
        {R"({"style": 3})", "/style: must be a string"},
        {R"({"style": "cel-rgb", "shades": 0})", "/shades: must be an integer from 1 to 16, got 0"},
        {R"({"style": "cel-rgb", "shades": 17})",
         "/shades: must be an integer from 1 to 16, got 17"},
        {R"({"style": "cel-rgb", "shades": 4.5})", "/shades: must be an integer"},
        {R"({"style": "cel-rgb", "shades": "four"})", "/shades: must be an integer from 1 to 16, "
                                                      "got \"four\""},
        {R"({"style": "cel-hsl", "dark_floor": -0.1})", "/dark_floor: must be a number in [0, 1]"},
        {R"({"style": "cel-hsl", "dark_floor": true})", "/dark_floor: must be a number"},
        {R"({"style": "cel-bands", "bands": 5})", "/bands: must be an integer from 1 to 4, got 5"},
        {R"({"style": "cel-bands", "thresholds": [0.3]})",
         "/thresholds: must be an array of bands - 1 = 2 increasing numbers"},
        {R"({"style": "cel-bands", "thresholds": 0.3})", "/thresholds: must be an array"},
        {R"({"style": "cel-bands", "thresholds": [0.6, 0.3]})",
         "/thresholds/1: must be greater than thresholds[0]"},
        {R"({"style": "cel-bands", "thresholds": [0.3, 1.0]})",
         "/thresholds/1: must be a number in (0, 1)"},
        {R"({"style": "cel-bands", "thresholds": [0.3, "x"]})", "/thresholds/1: must be a number"},
        {R"({"style": "cel-bands", "band_colors": [[0, 0, 0], [1, 1, 1]]})",
         "/band_colors: must be an array of bands = 3 colours"},
        {R"({"style": "cel-bands", "band_colors": [[0, 0, 0], [1, 1], [1, 1, 1]]})",
         "/band_colors/1: must be [x, y, z] with numbers in [0, 1]"},
        {R"({"style": "cel-bands", "band_colors": [[0, 0, 0], [1, 1, 1], [1, 2, 1]]})",
         "/band_colors/2: must be [x, y, z] with numbers in [0, 1], got [1,2,1]"},
        {R"({"style": "plain", "name": 7})", "/name: must be a string"},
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

TEST_F(Presets, ParsesTextWithASourceName) {
    auto style = m_styles.parse_preset(R"({"style": "cel-hsl", "shades": 6})", "node 'Bob'");
    ASSERT_TRUE(style) << style.error().message;
    EXPECT_EQ(applied(*style).second.shades, 6);
    auto bad = m_styles.parse_preset(R"({"style": "cel-hsl", "shades": 0})", "node 'Bob'");
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().kind, ErrorKind::InvalidInput);
    EXPECT_EQ(bad.error().message.rfind("node 'Bob': /shades:", 0), 0u) << bad.error().message;
}

} // namespace
