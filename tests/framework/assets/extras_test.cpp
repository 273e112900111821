// Inkwell's style schema in node extras (docs/assets.md): values, inheritance, unknown keys
// warn, bad values are errors naming the JSON path.
#include <ink/assets/gltf_loader.hpp>
#include <ink/test/gltf_writer.hpp>

#include <gtest/gtest.h>

namespace {

using namespace ink;
using namespace ink::assets;
using namespace ink::assets::fixtures;
using nlohmann::json;

class Extras : public ::testing::Test {
  protected:
    // A chain root -> child -> grandchild; `extras` per node (null for none).
    Result<Model> load(const json& root, const json& child = nullptr,
                       const json& grandchild = nullptr) {
        GltfWriter w;
        const int pos = w.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
        const int mesh = w.mesh({{"attributes", {{"POSITION", pos}}}});
        json nodes[3] = {{{"mesh", mesh}, {"children", {1}}},
                         {{"mesh", mesh}, {"children", {2}}},
                         {{"mesh", mesh}}};
        const json* extras[3] = {&root, &child, &grandchild};
        for (int i = 0; i < 3; ++i) {
            if (!extras[i]->is_null()) {
                nodes[i]["extras"] = *extras[i];
            }
            w.node(nodes[i]);
        }
        w.scene({0});
        return load_gltf(w.write_gltf(dir.path(), "x"));
    }

    TempDir dir;
};

TEST_F(Extras, TheIssueExample) {
    Result<Model> model =
        load({{"inkwell",
               {{"style", "cel-hsl"},
                {"shades", 4},
                {"outline", {{"method", "hull"}, {"width", 2.0}, {"color", {0, 0, 0}}}}}}});
    ASSERT_TRUE(model) << model.error().message;
    const Node& node = model->nodes[0];
    ASSERT_TRUE(node.style);
    EXPECT_EQ(node.style->model, scene::ShadingModel::CelHsl);
    EXPECT_EQ(node.style->shades, 4);
    ASSERT_TRUE(node.outline);
    EXPECT_TRUE(node.outline->enabled);
    EXPECT_EQ(node.outline->method, scene::OutlineMethod::Hull);
    EXPECT_FLOAT_EQ(node.outline->width, 2.0f);
    EXPECT_TRUE(model->warnings.empty());
}

TEST_F(Extras, EveryStyleNameAndField) {
    const std::pair<const char*, scene::ShadingModel> names[] = {
        {"plain", scene::ShadingModel::Plain},    {"cel-rgb", scene::ShadingModel::CelRgb},
        {"cel-hsl", scene::ShadingModel::CelHsl}, {"cel-bands", scene::ShadingModel::CelBands},
        {"hatch", scene::ShadingModel::Hatch},    {"combined", scene::ShadingModel::Combined}};
    for (const auto& [name, shading] : names) {
        Result<Model> model = load({{"inkwell", {{"style", name}}}});
        ASSERT_TRUE(model) << model.error().message;
        EXPECT_EQ(model->nodes[0].style->model, shading) << name;
    }
    Result<Model> model =
        load({{"inkwell",
               {{"style", "cel-bands"},
                {"bands", 2},
                {"thresholds", {0.3, 0.7}},
                {"band_colors", {{0.1, 0.2, 0.3}, {1, 1, 1}}},
                {"dark_floor", 0.2},
                {"hatch_scale", 3.5},
                {"outline", {{"method", "edges"}, {"unit", "world"}, {"width", 0.05}}}}}});
    ASSERT_TRUE(model) << model.error().message;
    const scene::Style& s = *model->nodes[0].style;
    EXPECT_EQ(s.bands, 2);
    EXPECT_FLOAT_EQ(s.thresholds[0], 0.3f);
    EXPECT_FLOAT_EQ(s.thresholds[1], 0.7f);
    EXPECT_EQ(s.band_colors[0], glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_FLOAT_EQ(s.dark_floor, 0.2f);
    EXPECT_FLOAT_EQ(s.hatch_scale, 3.5f);
    EXPECT_EQ(model->nodes[0].outline->method, scene::OutlineMethod::Edges);
    EXPECT_EQ(model->nodes[0].outline->unit, scene::OutlineUnit::World);
}

TEST_F(Extras, ChildrenInheritAndOverride) {
    Result<Model> model =
        load({{"inkwell", {{"style", "hatch"}, {"shades", 6}, {"outline", "hull"}}}},
             {{"inkwell", {{"shades", 3}, {"outline", false}}}});
    ASSERT_TRUE(model) << model.error().message;
    EXPECT_EQ(model->nodes[1].style->model, scene::ShadingModel::Hatch);
    EXPECT_EQ(model->nodes[1].style->shades, 3);
    EXPECT_FALSE(model->nodes[1].outline->enabled);
    EXPECT_EQ(model->nodes[2].style->shades, 3) << "the grandchild inherits the child's";
    EXPECT_TRUE(model->nodes[0].outline->enabled);

    Result<Model> plain = load(nullptr, {{"blender_prop", 1}});
    ASSERT_TRUE(plain);
    for (const Node& node : plain->nodes) {
        EXPECT_FALSE(node.style);
        EXPECT_FALSE(node.outline);
    }
    EXPECT_TRUE(plain->warnings.empty()) << "other custom properties are not ours to judge";
}

TEST_F(Extras, UnknownKeysWarn) {
    Result<Model> model =
        load({{"inkwell", {{"style", "plain"}, {"wobble", 3}, {"outline", {{"glow", 1}}}}}});
    ASSERT_TRUE(model) << model.error().message;
    int unknown = 0;
    for (const std::string& warning : model->warnings) {
        unknown += warning.find("unknown key ignored") != std::string::npos;
    }
    EXPECT_EQ(unknown, 2);
    EXPECT_EQ(model->nodes[0].style->model, scene::ShadingModel::Plain);
}

TEST_F(Extras, BadValuesAreErrorsWithTheirPath) {
    const std::pair<json, std::string> cases[] = {
        {{{"inkwell", {{"style", "toon"}}}}, "/nodes/0/extras/inkwell/style"},
        {{{"inkwell", {{"shades", 40}}}}, "/nodes/0/extras/inkwell/shades"},
        {{{"inkwell", {{"shades", 2.5}}}}, "/nodes/0/extras/inkwell/shades"},
        {{{"inkwell", {{"bands", 9}}}}, "/nodes/0/extras/inkwell/bands"},
        {{{"inkwell", {{"thresholds", {0.8, 0.2}}}}}, "/nodes/0/extras/inkwell/thresholds"},
        {{{"inkwell", {{"band_colors", {{2, 0, 0}}}}}}, "/nodes/0/extras/inkwell/band_colors"},
        {{{"inkwell", {{"outline", {{"width", -1}}}}}}, "/nodes/0/extras/inkwell/outline/width"},
        {{{"inkwell", {{"outline", {{"method", "glow"}}}}}},
         "/nodes/0/extras/inkwell/outline/method"},
        {{{"inkwell", {{"outline", {{"color", {0, 0}}}}}}},
         "/nodes/0/extras/inkwell/outline/color"},
        {{{"inkwell", {{"outline", 7}}}}, "/nodes/0/extras/inkwell/outline"},
        {{{"inkwell", "cel-hsl"}}, "/nodes/0/extras/inkwell"},
    };
    for (const auto& [extras, path] : cases) {
        Result<Model> model = load(extras);
        ASSERT_FALSE(model) << extras.dump();
        EXPECT_EQ(model.error().exit_code(), 2);
        EXPECT_NE(model.error().message.find(path + ":"), std::string::npos)
            << model.error().message;
    }
}

} // namespace
