// The framework's components are plain aggregates the ECS stores like any other.

#include "scene_test_util.hpp"

#include <ink/ecs/world.hpp>
#include <ink/scene/components.hpp>
#include <ink/scene/hierarchy.hpp>

#include <gtest/gtest.h>

namespace {

using namespace ink::scene;

TEST(SceneComponents, AllFrameworkComponentsLiveOnOneEntityWithSaneDefaults) {
    ink::ecs::World world;
    const ink::ecs::Entity e = world.create();
    world.emplace<Transform>(e);
    world.emplace<WorldTransform>(e);
    world.emplace<Name>(e, "lamp");
    world.emplace<Renderable>(e);
    world.emplace<Style>(e);
    world.emplace<Outline>(e);
    world.emplace<Camera>(e);
    world.emplace<Light>(e);
    EXPECT_TRUE(test::near(local_matrix(world.get<Transform>(e)), glm::mat4(1.0f)));
    EXPECT_TRUE(test::near(world.get<WorldTransform>(e).matrix, glm::mat4(1.0f)));
    EXPECT_EQ(world.get<Name>(e).value, "lamp");
    EXPECT_TRUE(world.get<Renderable>(e).visible);
    EXPECT_FALSE(world.get<Renderable>(e).mesh.valid());
    EXPECT_EQ(world.get<Style>(e).id, ink::scene::DEFAULT_STYLE);
    EXPECT_TRUE(world.get<Outline>(e).enabled);
    EXPECT_TRUE(world.get<Camera>(e).active);
    EXPECT_EQ(world.get<Light>(e).type, LightType::Point);
    // A renderer-style query over them.
    std::size_t drawn = 0;
    world.view<const WorldTransform, const Renderable, const Style>(ink::ecs::exclude<Camera>)
        .each([&](const WorldTransform&, const Renderable&, const Style&) { ++drawn; });
    EXPECT_EQ(drawn, 0u);
    world.remove<Camera>(e);
    world.view<const WorldTransform, const Renderable, const Style>(ink::ecs::exclude<Camera>)
        .each([&](const WorldTransform&, const Renderable&, const Style&) { ++drawn; });
    EXPECT_EQ(drawn, 1u);
    world.destroy(e);
    EXPECT_EQ(world.count<Name>(), 0u);
}

} // namespace
