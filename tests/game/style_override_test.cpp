// The number keys' looks: every object one style, then each its own again; styles that are not
// built draw plain with one warning.
#include "style_override.hpp"

#include <ink/scene/hierarchy.hpp>
#include <ink/styles/builtin.hpp>

#include <gtest/gtest.h>

namespace {

using namespace ink;
using namespace ink::game;
using scene::ShadingModel;

TEST(StyleOverride, KeysMapToStyles) {
    EXPECT_EQ(style_choice_of_key(0), StyleOverride::LEVEL_STYLES);
    EXPECT_EQ(style_choice_of_key(1), 0);
    EXPECT_EQ(style_choice_of_key(6), 5);
    EXPECT_EQ(style_choice_of_key(7), std::nullopt);
}

TEST(StyleOverride, OverridesEveryObjectAndRestoresEachOwnStyle) {
    render::StyleLibrary styles;
    styles::register_builtin_styles(styles);
    ecs::World world;
    auto object = [&](std::optional<scene::Style> style) {
        const ecs::Entity e = world.create();
        world.emplace<scene::Renderable>(e);
        if (style) {
            world.emplace<scene::Style>(e, *style);
        }
        return e;
    };
    scene::Style hsl;
    hsl.model = ShadingModel::CelHsl;
    hsl.shades = 6;
    scene::Style bands;
    bands.model = ShadingModel::CelBands;
    bands.bands = 2;
    const ecs::Entity a = object(hsl);
    const ecs::Entity b = object(bands);
    const ecs::Entity c = object(std::nullopt);

    StyleOverride looks;
    looks.capture(world, styles);
    EXPECT_EQ(world.get<scene::Style>(a).model, ShadingModel::CelHsl);
    EXPECT_FALSE(world.has<scene::Style>(c));

    looks.apply(world, styles, *style_choice_of_key(2)); // cel-rgb
    for (const ecs::Entity e : {a, b, c}) {
        ASSERT_TRUE(world.has<scene::Style>(e));
        EXPECT_EQ(world.get<scene::Style>(e).model, ShadingModel::CelRgb);
    }
    EXPECT_EQ(world.get<scene::Style>(a).shades, 6) << "the object's parameters stay";
    EXPECT_EQ(looks.styles_in_use(world), std::vector<std::string>{"cel-rgb"});

    looks.apply(world, styles, StyleOverride::LEVEL_STYLES);
    EXPECT_EQ(world.get<scene::Style>(a).model, ShadingModel::CelHsl);
    EXPECT_EQ(world.get<scene::Style>(b).model, ShadingModel::CelBands);
    EXPECT_EQ(world.get<scene::Style>(b).bands, 2);
    EXPECT_FALSE(world.has<scene::Style>(c)) << "an object without a style gets none back";
}

TEST(StyleOverride, StylesNotBuiltDrawPlainAndAreWarnedAboutOnce) {
    render::StyleLibrary styles;
    styles::register_builtin_styles(styles);
    ecs::World world;
    const ecs::Entity e = world.create();
    world.emplace<scene::Renderable>(e);
    scene::Style hatch;
    hatch.model = ShadingModel::Hatch;
    world.emplace<scene::Style>(e, hatch);
    StyleOverride looks;
    looks.capture(world, styles);
    if (styles.find(ShadingModel::Hatch) != nullptr) {
        EXPECT_EQ(world.get<scene::Style>(e).model, ShadingModel::Hatch) << "built: its own look";
        EXPECT_TRUE(looks.fallbacks().empty());
        return;
    }
    EXPECT_EQ(world.get<scene::Style>(e).model, ShadingModel::Plain);
    EXPECT_EQ(looks.fallbacks(), std::set<std::string>{"hatch"});
    looks.apply(world, styles, 4); // key 5: hatch for everything
    looks.apply(world, styles, StyleOverride::LEVEL_STYLES);
    EXPECT_EQ(looks.fallbacks().size(), 1u) << "one warning per style";
    EXPECT_EQ(world.get<scene::Style>(e).model, ShadingModel::Plain);
}

} // namespace
