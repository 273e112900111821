// Inkwell's look in node extras (docs/assets.md): the loader merges each node's `inkwell` object
// over its parent's, and the application's style library reads it (app::parse_node_looks, the
// parser levels and presets use): values, inheritance, unknown keys warn once, bad values are
// errors naming the JSON pointer of the node that wrote them.
#include <ink/app/level.hpp>
#include <ink/assets/gltf_loader.hpp>
#include <ink/ecs/world.hpp>
#include <ink/styles/builtin.hpp>
#include <ink/styles/cel_params.hpp>
#include <ink/test/gltf_writer.hpp>

#include <gtest/gtest.h>

namespace {

using namespace ink;
using namespace ink::assets;
using namespace ink::assets::fixtures;
using nlohmann::json;
using styles::CelParams;

class Extras : public ::testing::Test {
  protected:
    void SetUp() override { ASSERT_TRUE(styles::add_builtin_styles(m_styles)); }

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
    // The looks of a loaded chain.
    Result<std::vector<std::optional<render::ObjectLook>>> looks(const Model& model) {
        m_warnings.clear();
        return app::parse_node_looks(m_styles, model, "x.gltf", m_warnings);
    }
    // The style name and cel parameters a look gives an entity.
    std::pair<std::string, CelParams> applied(const render::ObjectLook& look) {
        const ecs::Entity e = m_world.create();
        render::apply_look(look, m_world, e);
        const CelParams* p = m_world.try_get<CelParams>(e);
        return {std::string(m_styles.name_of(m_world.get<scene::Style>(e).id)),
                p != nullptr ? *p : CelParams{}};
    }
    // The error message of loading and reading `extras` on the root ("" when both succeed).
    std::string error_of(const json& extras) {
        Result<Model> model = load(extras);
        if (!model) {
            return model.error().message;
        }
        auto l = looks(*model);
        return l ? std::string() : l.error().message;
    }

    TempDir dir;
    render::StyleLibrary m_styles;
    ecs::World m_world;
    std::vector<std::string> m_warnings;
};

TEST_F(Extras, TheIssueExample) {
    Result<Model> model =
        load({{"inkwell",
               {{"style", "cel-hsl"},
                {"shades", 4},
                {"outline", {{"method", "hull"}, {"width", 2.0}, {"color", {0, 0, 0}}}}}}});
    ASSERT_TRUE(model) << model.error().message;
    auto l = looks(*model);
    ASSERT_TRUE(l) << l.error().message;
    const render::ObjectLook& look = *(*l)[0];
    ASSERT_TRUE(look.style);
    EXPECT_EQ(applied(look).first, "cel-hsl");
    EXPECT_EQ(applied(look).second.shades, 4);
    ASSERT_TRUE(look.outline);
    EXPECT_TRUE(look.outline->enabled);
    EXPECT_EQ(look.outline->method, scene::OutlineMethod::Hull);
    EXPECT_FLOAT_EQ(look.outline->width, 2.0f);
    EXPECT_TRUE(model->warnings.empty());
    EXPECT_TRUE(m_warnings.empty());
}

TEST_F(Extras, EveryStyleNameAndField) {
    for (const std::string& name : m_styles.names()) {
        Result<Model> model = load({{"inkwell", {{"style", name}}}});
        ASSERT_TRUE(model) << model.error().message;
        auto l = looks(*model);
        ASSERT_TRUE(l) << l.error().message;
        EXPECT_EQ(applied(*(*l)[0]).first, name);
    }
    Result<Model> model =
        load({{"inkwell",
               {{"style", "cel-bands"},
                {"bands", 2},
                {"thresholds", {0.3}},
                {"band_colors", {{0.1, 0.2, 0.3}, {1, 1, 1}}},
                {"dark_floor", 0.2},
                {"outline", {{"method", "edges"}, {"unit", "world"}, {"width", 0.05}}}}}});
    ASSERT_TRUE(model) << model.error().message;
    auto l = looks(*model);
    ASSERT_TRUE(l) << l.error().message;
    const CelParams p = applied(*(*l)[0]).second;
    EXPECT_EQ(p.bands, 2);
    EXPECT_FLOAT_EQ(p.thresholds[0], 0.3f);
    EXPECT_EQ(p.band_colors[0], glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_FLOAT_EQ(p.dark_floor, 0.2f);
    EXPECT_EQ((*l)[0]->outline->method, scene::OutlineMethod::Edges);
    EXPECT_EQ((*l)[0]->outline->unit, scene::OutlineUnit::World);
    EXPECT_TRUE(m_warnings.empty()) << m_warnings.front();
}

TEST_F(Extras, ChildrenInheritAndOverride) {
    Result<Model> model = load(
        {{"inkwell",
          {{"style", "cel-rgb"}, {"shades", 6}, {"outline", {{"method", "hull"}, {"width", 3}}}}}},
        {{"inkwell", {{"shades", 3}, {"outline", {{"color", {1, 0, 0}}}}}}},
        {{"inkwell", {{"outline", false}}}});
    ASSERT_TRUE(model) << model.error().message;
    auto l = looks(*model);
    ASSERT_TRUE(l) << l.error().message;
    EXPECT_EQ(applied(*(*l)[1]).first, "cel-rgb") << "the child keeps its parent's style";
    EXPECT_EQ(applied(*(*l)[1]).second.shades, 3);
    EXPECT_EQ(applied(*(*l)[2]).second.shades, 3) << "the grandchild inherits the child's";
    const scene::Outline& child = *(*l)[1]->outline;
    EXPECT_TRUE(child.enabled);
    EXPECT_FLOAT_EQ(child.width, 3.0f) << "an outline object merges key by key";
    EXPECT_EQ(child.color, glm::vec3(1, 0, 0));
    EXPECT_FALSE((*l)[2]->outline->enabled);
    EXPECT_TRUE((*l)[0]->outline->enabled);

    Result<Model> plain = load(nullptr, {{"blender_prop", 1}});
    ASSERT_TRUE(plain);
    auto none = looks(*plain);
    ASSERT_TRUE(none);
    for (const auto& look : *none) {
        EXPECT_FALSE(look.has_value());
    }
    EXPECT_TRUE(plain->warnings.empty()) << "other custom properties are not ours to judge";
}

TEST_F(Extras, OnlyAnOutlineGivesNoStyle) {
    Result<Model> model = load({{"inkwell", {{"outline", "edges"}}}});
    ASSERT_TRUE(model);
    auto l = looks(*model);
    ASSERT_TRUE(l);
    EXPECT_FALSE((*l)[0]->style);
    EXPECT_EQ((*l)[0]->outline->method, scene::OutlineMethod::Edges);
}

TEST_F(Extras, UnknownKeysWarnOnceThoughChildrenInheritThem) {
    Result<Model> model =
        load({{"inkwell", {{"style", "plain"}, {"wobble", 3}, {"outline", {{"glow", 1}}}}}});
    ASSERT_TRUE(model) << model.error().message;
    auto l = looks(*model);
    ASSERT_TRUE(l) << l.error().message;
    ASSERT_EQ(m_warnings.size(), 2u);
    EXPECT_NE(m_warnings[0].find("x.gltf: /nodes/0/extras/inkwell/outline/glow: unknown key"),
              std::string::npos)
        << m_warnings[0];
    EXPECT_NE(m_warnings[1].find("/nodes/0/extras/inkwell/wobble: unknown key"), std::string::npos)
        << m_warnings[1];
    EXPECT_EQ(applied(*(*l)[2]).first, "plain");
}

TEST_F(Extras, BadValuesAreErrorsWithThePathOfTheNodeThatWroteThem) {
    const std::pair<json, std::string> cases[] = {
        {{{"inkwell", {{"style", "toon"}}}}, "/nodes/0/extras/inkwell/style"},
        {{{"inkwell", {{"style", "cel-rgb"}, {"shades", 40}}}}, "/nodes/0/extras/inkwell/shades"},
        {{{"inkwell", {{"style", "cel-rgb"}, {"shades", 2.5}}}}, "/nodes/0/extras/inkwell/shades"},
        {{{"inkwell", {{"style", "cel-bands"}, {"bands", 9}}}}, "/nodes/0/extras/inkwell/bands"},
        {{{"inkwell", {{"style", "cel-bands"}, {"thresholds", {0.8, 0.2}}}}},
         "/nodes/0/extras/inkwell/thresholds/1"},
        {{{"inkwell", {{"style", "cel-bands"}, {"band_colors", {{2, 0, 0}}}}}},
         "/nodes/0/extras/inkwell/band_colors"},
        {{{"inkwell", {{"outline", {{"width", -1}}}}}}, "/nodes/0/extras/inkwell/outline/width"},
        {{{"inkwell", {{"outline", {{"method", "glow"}}}}}},
         "/nodes/0/extras/inkwell/outline/method"},
        {{{"inkwell", {{"outline", {{"color", {0, 0}}}}}}},
         "/nodes/0/extras/inkwell/outline/color"},
        {{{"inkwell", {{"outline", 7}}}}, "/nodes/0/extras/inkwell/outline"},
        {{{"inkwell", "cel-hsl"}}, "/nodes/0/extras/inkwell"},
    };
    for (const auto& [extras, path] : cases) {
        const std::string message = error_of(extras);
        ASSERT_FALSE(message.empty()) << extras.dump();
        EXPECT_NE(message.find(path + ":"), std::string::npos) << message;
    }
    // A bad value a parent wrote is reported at the parent, though its child reads it too.
    Result<Model> model =
        load({{"inkwell", {{"style", "cel-rgb"}}}}, {{"inkwell", {{"shades", 99}}}});
    ASSERT_TRUE(model);
    auto l = looks(*model);
    ASSERT_FALSE(l);
    EXPECT_NE(l.error().message.find("x.gltf: /nodes/1/extras/inkwell/shades: must be an "
                                     "integer from 1 to 16, got 99"),
              std::string::npos)
        << l.error().message;
    EXPECT_EQ(l.error().exit_code(), 2);
}

TEST_F(Extras, UnregisteredStylesAreRefusedOrDrawnAsTheDefaultWithOneWarning) {
    // A root in a style no plugin registered, with its own key and an outline; a child inherits
    // it, a grandchild picks a registered style.
    Result<Model> model = load({{"inkwell",
                                 {{"style", "watercolour"},
                                  {"wash", 2.0},
                                  {"outline", {{"method", "edges"}, {"width", 1.5}}}}}},
                               nullptr, {{"inkwell", {{"style", "cel-bands"}}}});
    ASSERT_TRUE(model) << model.error().message;
    auto refused = looks(*model);
    ASSERT_FALSE(refused) << "the default: a misspelt style is an error";
    EXPECT_NE(refused.error().message.find("/nodes/0/extras/inkwell/style: unknown style "
                                           "\"watercolour\""),
              std::string::npos)
        << refused.error().message;

    m_warnings.clear();
    auto l =
        app::parse_node_looks(m_styles, *model, "x.gltf", m_warnings, app::UnknownStyle::Plain);
    ASSERT_TRUE(l) << l.error().message;
    // One warning for the style, none for its keys where it is missing; the grandchild in a
    // registered style inherits wash, a key cel-bands does not know.
    ASSERT_EQ(m_warnings.size(), 2u);
    EXPECT_NE(m_warnings[1].find("wash"), std::string::npos) << m_warnings[1];
    EXPECT_EQ(m_warnings[0], "x.gltf: style \"watercolour\" is not registered (registered: "
                             "plain, cel-rgb, cel-hsl, cel-bands, hatch, combined); its nodes "
                             "are drawn as plain");
    for (int node : {0, 1}) {
        ASSERT_TRUE((*l)[node] && (*l)[node]->style && (*l)[node]->outline) << node;
        EXPECT_EQ(applied(*(*l)[node]).first, "plain") << node;
        EXPECT_EQ((*l)[node]->outline->method, scene::OutlineMethod::Edges) << "outline kept";
        EXPECT_FLOAT_EQ((*l)[node]->outline->width, 1.5f);
    }
    ASSERT_TRUE((*l)[2] && (*l)[2]->style);
    EXPECT_EQ(applied(*(*l)[2]).first, "cel-bands") << "a registered style is read as usual";
}

TEST_F(Extras, EachNodeKeepsItsOwnExtras) {
    // Keys that are not Inkwell's stay readable for the application (the game's collide and
    // spawn); only the node's own extras, nothing inherited.
    Result<Model> model = load({{"collide", false}, {"inkwell", {{"style", "cel-hsl"}}}},
                               {{"spawn", true}, {"note", "caf\xc3\xa9"}, {"n", 2.5}});
    ASSERT_TRUE(model) << model.error().message;
    ASSERT_EQ(model->nodes.size(), 3u);
    const json& root = model->nodes[0].extras;
    EXPECT_EQ(root["collide"], false);
    EXPECT_EQ(root["inkwell"]["style"], "cel-hsl");
    const json& child = model->nodes[1].extras;
    EXPECT_EQ(child["spawn"], true);
    EXPECT_EQ(child["note"], "caf\xc3\xa9");
    EXPECT_DOUBLE_EQ(child["n"].get<double>(), 2.5);
    EXPECT_FALSE(child.contains("collide")) << "extras are not inherited";
    EXPECT_TRUE(model->nodes[2].extras.is_null()) << "no extras: null";
}

} // namespace
