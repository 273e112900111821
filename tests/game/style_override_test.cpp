// The number keys' looks: every object one style, then each its own again; styles no plugin
// registers draw as the default style with one warning.
#include "style_override.hpp"

#include <ink/styles/builtin.hpp>
#include <ink/styles/cel_params.hpp>

#include <gtest/gtest.h>

namespace {

using namespace ink;
using namespace ink::game;

class StyleOverrideTest : public ::testing::Test {
  protected:
    void SetUp() override { ASSERT_TRUE(styles::add_builtin_styles(m_styles).ok()); }
    scene::StyleId id(std::string_view name) const { return m_styles.id_named(name).value(); }
    ecs::Entity object(std::optional<std::string_view> style) {
        const ecs::Entity e = m_world.create();
        m_world.emplace<scene::Renderable>(e);
        if (style) {
            m_world.emplace<scene::Style>(e, scene::Style{id(*style)});
        }
        return e;
    }
    render::StyleLibrary m_styles;
    ecs::World m_world;
};

TEST(StyleOverrideKeys, KeysMapToStyles) {
    EXPECT_EQ(style_choice_of_key(0), StyleOverride::LEVEL_STYLES);
    EXPECT_EQ(style_choice_of_key(1), 0);
    EXPECT_EQ(style_choice_of_key(6), 5);
    EXPECT_EQ(style_choice_of_key(7), std::nullopt);
    EXPECT_EQ(KEY_STYLES[4], "hatch");
}

TEST_F(StyleOverrideTest, OverridesEveryObjectAndRestoresEachOwnStyle) {
    const ecs::Entity a = object("cel-hsl");
    m_world.emplace<styles::CelParams>(a).shades = 6;
    const ecs::Entity b = object("cel-bands");
    const ecs::Entity c = object(std::nullopt);

    StyleOverride looks;
    looks.capture(m_world);
    looks.apply(m_world, m_styles, *style_choice_of_key(2)); // cel-rgb
    for (const ecs::Entity e : {a, b, c}) {
        ASSERT_TRUE(m_world.has<scene::Style>(e));
        EXPECT_EQ(m_world.get<scene::Style>(e).id, id("cel-rgb"));
    }
    EXPECT_EQ(m_world.get<styles::CelParams>(a).shades, 6) << "the object's parameters stay";
    EXPECT_EQ(looks.styles_in_use(m_world, m_styles), std::vector<std::string>{"cel-rgb"});
    EXPECT_TRUE(looks.fallbacks().empty());

    looks.apply(m_world, m_styles, StyleOverride::LEVEL_STYLES);
    EXPECT_EQ(m_world.get<scene::Style>(a).id, id("cel-hsl"));
    EXPECT_EQ(m_world.get<scene::Style>(b).id, id("cel-bands"));
    EXPECT_FALSE(m_world.has<scene::Style>(c)) << "an object without a style gets none back";
    EXPECT_EQ(looks.styles_in_use(m_world, m_styles),
              (std::vector<std::string>{"cel-hsl", "cel-bands", "plain"}));
}

TEST_F(StyleOverrideTest, UnregisteredStylesDrawAsTheDefaultAndAreWarnedAboutOnce) {
    const ecs::Entity e = object("cel-hsl");
    StyleOverride looks;
    looks.capture(m_world);
    looks.apply(m_world, m_styles, 4); // key 5: hatch
    if (m_styles.id_named("hatch")) {
        EXPECT_EQ(m_world.get<scene::Style>(e).id, id("hatch")) << "registered: its own look";
        EXPECT_TRUE(looks.fallbacks().empty());
        return;
    }
    EXPECT_EQ(m_world.get<scene::Style>(e).id, scene::DEFAULT_STYLE);
    looks.apply(m_world, m_styles, StyleOverride::LEVEL_STYLES);
    EXPECT_EQ(m_world.get<scene::Style>(e).id, id("cel-hsl"));
    looks.apply(m_world, m_styles, 4);
    looks.apply(m_world, m_styles, 5); // key 6: combined
    EXPECT_EQ(looks.fallbacks(), (std::set<std::string>{"combined", "hatch"}))
        << "one warning per style";
}

} // namespace
