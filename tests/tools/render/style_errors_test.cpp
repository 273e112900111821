// One style parser for level files, glTF node extras and presets: inkwell-render --scene refuses
// a bad parameter or an unknown style in each with one line naming the file and the JSON
// pointer, and exit code 2 (never a silent clamp or truncation).
#include <ink/test/tool_process.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using ink::test::unique_temp;
using nlohmann::json;

const fs::path TOOL = ink::test::tool_path("inkwell-render");

// The values every path must refuse, and the message part each gives after the pointer.
const std::pair<json, std::string> BAD_SHADES[] = {
    {2.7, "must be an integer from 1 to 16, got 2.7"},
    {0, "must be an integer from 1 to 16, got 0"},
    {99, "must be an integer from 1 to 16, got 99"},
};

// Runs the tool on `scene`; expects exit 2 and exactly one line holding every part of `want`.
void expect_refused(const fs::path& scene, const std::vector<std::string>& want,
                    const std::string& env = "") {
    const fs::path out = unique_temp("refused.png");
    const ink::test::ToolResult r =
        ink::test::run_tool(TOOL, "--scene " + scene.string() + " --out " + out.string(), env);
    EXPECT_EQ(r.code, 2) << r.all();
    std::string err = r.err;
    // The device line is logged before the scene loads; the refusal is the tool's one line.
    std::string line;
    std::size_t lines = 0;
    std::size_t start = 0;
    while (start < err.size()) {
        const std::size_t end = std::min(err.find('\n', start), err.size());
        const std::string l = err.substr(start, end - start);
        if (l.rfind("inkwell-render: ", 0) == 0) {
            line = l;
            ++lines;
        }
        start = end + 1;
    }
    EXPECT_EQ(lines, 1u) << err;
    for (const std::string& part : want) {
        EXPECT_NE(line.find(part), std::string::npos) << "want '" << part << "' in: " << line;
    }
    EXPECT_FALSE(fs::exists(out));
}

fs::path write_json(const json& doc, const std::string& name) {
    const fs::path path = unique_temp(name);
    std::ofstream(path) << doc.dump(2);
    return path;
}

json level_with(const json& object) {
    return {{"inkwell_level", 1}, {"objects", {{{"mesh", "plane"}}, object}}};
}

TEST(StyleErrors, LevelFilesRefuseBadParametersAndUnknownStyles) {
    for (const auto& [value, message] : BAD_SHADES) {
        const fs::path level = write_json(
            level_with({{"mesh", "sphere"}, {"style", "cel-hsl"}, {"shades", value}}), "l.json");
        expect_refused(level, {level.filename().string() + ": /objects/1/shades: " + message});
        fs::remove(level);
    }
    const fs::path level =
        write_json(level_with({{"mesh", "sphere"}, {"style", "toon"}}), "l.json");
    expect_refused(level, {level.filename().string() + ": /objects/1/style: unknown style "
                                                       "\"toon\" (registered: plain, cel-rgb"});
    fs::remove(level);
}

TEST(StyleErrors, GltfNodeExtrasRefuseBadParametersAndUnknownStyles) {
    std::ifstream in(std::string(INK_SOURCE_DIR) + "/assets/scenes/style-mix.gltf");
    const json base = json::parse(in);
    std::size_t node = 0;
    while (node < base["nodes"].size() && base["nodes"][node]
                                                  .value("extras", json::object())
                                                  .value("inkwell", json::object())
                                                  .value("style", "") != "cel-hsl") {
        ++node;
    }
    ASSERT_LT(node, base["nodes"].size()) << "style-mix.gltf has a cel-hsl node";
    const std::string at = "/nodes/" + std::to_string(node) + "/extras/inkwell/";
    for (const auto& [value, message] : BAD_SHADES) {
        json doc = base;
        doc["nodes"][node]["extras"]["inkwell"]["shades"] = value;
        const fs::path scene = write_json(doc, "x.gltf");
        expect_refused(scene, {scene.filename().string() + ": " + at + "shades: " + message});
        fs::remove(scene);
    }
    json doc = base;
    doc["nodes"][node]["extras"]["inkwell"]["style"] = "toon";
    const fs::path scene = write_json(doc, "x.gltf");
    expect_refused(scene, {at + "style: unknown style \"toon\" (registered: plain"});
    fs::remove(scene);
}

TEST(StyleErrors, PresetsRefuseBadParametersAndUnknownStyles) {
    // A level object starting from a preset: the preset file is parsed by the same parser.
    const fs::path assets = unique_temp("assets");
    fs::create_directories(assets / "styles");
    const fs::path level =
        write_json(level_with({{"mesh", "sphere"}, {"preset", "bad"}}), "l.json");
    const std::string env = "INK_ASSET_DIR=" + assets.string();
    const fs::path preset = assets / "styles" / "bad.json";
    for (const auto& [value, message] : BAD_SHADES) {
        std::ofstream(preset) << json{{"style", "cel-hsl"}, {"shades", value}}.dump();
        expect_refused(level, {preset.string() + ": /shades: " + message}, env);
    }
    std::ofstream(preset) << R"({"style": "toon"})";
    expect_refused(level, {preset.string() + ": /style: unknown style \"toon\""}, env);
    // A preset nobody shipped, and a name that could leave the preset folder.
    const fs::path missing =
        write_json(level_with({{"mesh", "sphere"}, {"preset", "nope"}}), "l.json");
    expect_refused(missing, {"/objects/1/preset: no preset \"nope\""}, env);
    const fs::path escape =
        write_json(level_with({{"mesh", "sphere"}, {"preset", "../../etc/passwd"}}), "l.json");
    expect_refused(escape, {"/objects/1/preset: must be a preset name"}, env);
    for (const fs::path& p : {level, missing, escape}) {
        fs::remove(p);
    }
    fs::remove_all(assets);
}

TEST(StyleErrors, AGoodPresetRenders) {
    const fs::path level = write_json(
        level_with({{"mesh", "sphere"}, {"preset", "cel-bands-toon"}, {"bands", 3}}), "l.json");
    const fs::path out = unique_temp("preset.png");
    const ink::test::ToolResult r =
        ink::test::run_tool(TOOL, "--scene " + level.string() +
                                      " --width 160 --height 90 --validate --out " + out.string());
    EXPECT_EQ(r.code, 0) << r.all();
    EXPECT_TRUE(fs::exists(out));
    fs::remove(out);
    fs::remove(level);
}

} // namespace
