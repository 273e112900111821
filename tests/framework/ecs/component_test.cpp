#include "test_types.hpp"

#include <ink/ecs/world.hpp>

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace {

using ink::ecs::Entity;
using ink::ecs::World;
using namespace ink::ecs::test;

TEST(EcsComponent, EmplaceGetTryGetHasRemove) {
    World world;
    const Entity e = world.create();
    EXPECT_FALSE(world.has<Position>(e));
    EXPECT_EQ(world.try_get<Position>(e), nullptr);
    Position& p = world.emplace<Position>(e, 1.0f, 2.0f);
    EXPECT_FLOAT_EQ(p.x, 1.0f);
    EXPECT_TRUE(world.has<Position>(e));
    EXPECT_EQ(&world.get<Position>(e), &p);
    EXPECT_EQ(world.try_get<Position>(e), &p);
    const World& cworld = world;
    EXPECT_FLOAT_EQ(cworld.get<Position>(e).y, 2.0f);
    EXPECT_EQ(cworld.try_get<Velocity>(e), nullptr);
    EXPECT_TRUE(world.remove<Position>(e));
    EXPECT_FALSE(world.remove<Position>(e));
    EXPECT_FALSE(world.has<Position>(e));
    EXPECT_EQ(world.count<Position>(), 0u);
}

TEST(EcsComponent, AggregatesAndConstructorsAndMoveOnlyTypes) {
    World world;
    const Entity e = world.create();
    world.emplace<Label>(e, "hello");
    world.emplace<Owned>(e, std::make_unique<int>(7));
    world.emplace<Frozen>(e);
    EXPECT_EQ(world.get<Label>(e).text, "hello");
    EXPECT_EQ(*world.get<Owned>(e).value, 7);
    EXPECT_TRUE(world.has<Frozen>(e));
    world.emplace<std::vector<int>>(e, 3u, 9); // a non-aggregate: constructor arguments
    EXPECT_EQ(world.get<std::vector<int>>(e), (std::vector<int>{9, 9, 9}));
}

TEST(EcsComponent, EmplaceOrReplace) {
    World world;
    const Entity e = world.create();
    world.emplace_or_replace<Label>(e, "first");
    EXPECT_EQ(world.get<Label>(e).text, "first");
    world.emplace_or_replace<Label>(e, "second");
    EXPECT_EQ(world.get<Label>(e).text, "second");
    EXPECT_EQ(world.count<Label>(), 1u);
}

TEST(EcsComponent, SwapAndPopKeepsOtherEntitiesIntact) {
    World world;
    std::vector<Entity> es;
    for (int i = 0; i < 5; ++i) {
        es.push_back(world.create());
        world.emplace<Label>(es.back(), "label" + std::to_string(i));
    }
    const ink::ecs::Pool<Label>& pool = *std::as_const(world).storage<Label>();
    ASSERT_EQ(pool.dense_at(1), es[1]);
    world.remove<Label>(es[1]); // the last element moves into the hole
    EXPECT_EQ(pool.size(), 4u);
    EXPECT_EQ(pool.dense_size(), 4u);
    EXPECT_EQ(pool.dense_at(1), es[4]);
    EXPECT_EQ(pool.at(1).text, "label4");
    for (int i : {0, 2, 3, 4}) {
        EXPECT_EQ(world.get<Label>(es[i]).text, "label" + std::to_string(i));
    }
    world.remove<Label>(es[4]); // now at position 1 again
    world.remove<Label>(es[3]); // the last one: plain pop
    EXPECT_EQ(pool.size(), 2u);
    EXPECT_EQ(world.get<Label>(es[0]).text, "label0");
    EXPECT_EQ(world.get<Label>(es[2]).text, "label2");
}

TEST(EcsComponent, DestroyRemovesEveryComponent) {
    World world;
    const Entity e = world.create();
    const Entity other = world.create();
    world.emplace<Position>(e);
    world.emplace<Velocity>(e);
    world.emplace<Label>(e, "gone");
    world.emplace<Label>(other, "stays");
    world.destroy(e);
    EXPECT_EQ(world.count<Position>(), 0u);
    EXPECT_EQ(world.count<Velocity>(), 0u);
    EXPECT_EQ(world.count<Label>(), 1u);
    EXPECT_EQ(world.get<Label>(other).text, "stays");
    // A new entity on the recycled index starts with nothing.
    const Entity fresh = world.create();
    ASSERT_EQ(fresh.index(), e.index());
    EXPECT_FALSE(world.has<Position>(fresh));
    EXPECT_FALSE(world.has<Label>(fresh));
}

TEST(EcsComponent, ReferencesSurviveGrowth) {
    World world;
    const Entity first = world.create();
    Position* p = &world.emplace<Position>(first, 42.0f, 0.0f);
    for (int i = 0; i < 10'000; ++i) { // many pages
        world.emplace<Position>(world.create());
    }
    EXPECT_EQ(p, &world.get<Position>(first));
    EXPECT_FLOAT_EQ(p->x, 42.0f);
}

TEST(EcsComponent, ManyEntitiesAcrossSparsePages) {
    World world;
    std::vector<Entity> es;
    for (int i = 0; i < 20'000; ++i) {
        es.push_back(world.create());
    }
    // Only high indices get the component: the sparse pages below stay unallocated.
    for (int i = 19'000; i < 20'000; ++i) {
        world.emplace<Health>(es[i], i);
    }
    for (int i = 0; i < 20'000; ++i) {
        ASSERT_EQ(world.has<Health>(es[i]), i >= 19'000);
    }
    EXPECT_EQ(world.get<Health>(es[19'500]).value, 19'500);
}

TEST(EcsComponent, ArrangeReordersAndKeepsValuesAndTicks) {
    World world;
    std::vector<Entity> es;
    for (int i = 0; i < 6; ++i) {
        es.push_back(world.create());
        world.emplace<Label>(es.back(), "v" + std::to_string(i));
        world.increment_change_tick();
    }
    ink::ecs::Pool<Label>& pool = world.storage<Label>();
    const std::uint32_t layout = pool.layout_version();
    const ink::ecs::Tick tick_of_4 = world.changed_tick<Label>(es[4]);
    const Entity stranger = world.create(); // no Label: skipped
    const std::vector<Entity> order{es[4], stranger, es[1], es[5]};
    pool.arrange(order);
    EXPECT_NE(pool.layout_version(), layout);
    EXPECT_EQ(pool.dense_at(0), es[4]);
    EXPECT_EQ(pool.dense_at(1), es[1]);
    EXPECT_EQ(pool.dense_at(2), es[5]);
    EXPECT_EQ(pool.at(0).text, "v4");
    EXPECT_EQ(world.changed_tick<Label>(es[4]), tick_of_4);
    for (int i = 0; i < 6; ++i) {
        EXPECT_EQ(world.get<Label>(es[i]).text, "v" + std::to_string(i));
    }
}

TEST(EcsComponent, LayoutVersionChangesOnRemovalOnly) {
    World world;
    const Entity a = world.create();
    const Entity b = world.create();
    world.emplace<Health>(a);
    const ink::ecs::Pool<Health>& pool = world.storage<Health>();
    const std::uint32_t v0 = pool.layout_version();
    world.emplace<Health>(b); // appends move nothing
    world.patch<Health>(a).value = 3;
    EXPECT_EQ(pool.layout_version(), v0);
    world.remove<Health>(a);
    EXPECT_NE(pool.layout_version(), v0);
}

TEST(EcsComponentDeathTest, ArrangeWhileIteratingIsAnError) {
    World world;
    const Entity e = world.create();
    world.emplace<Health>(e);
    const std::vector<Entity> order{e};
    EXPECT_DEATH(
        world.view<Health>().each([&](Health&) { world.storage<Health>().arrange(order); }),
        "arrange: not while a view iterates the pool");
}

TEST(EcsComponentDeathTest, GetOnStaleHandleIsAnError) {
    World world;
    const Entity old = world.create();
    world.emplace<Position>(old, 1.0f, 1.0f);
    world.destroy(old);
    const Entity fresh = world.create(); // same index, has a Position
    world.emplace<Position>(fresh, 2.0f, 2.0f);
    ASSERT_EQ(fresh.index(), old.index());
    EXPECT_DEATH((void)world.get<Position>(old), "get: stale entity or component absent");
    EXPECT_DEATH((void)world.patch<Position>(old), "patch: stale entity or component absent");
}

TEST(EcsComponentDeathTest, GetAbsentAndDoubleEmplaceAreErrors) {
    World world;
    const Entity e = world.create();
    EXPECT_DEATH((void)world.get<Velocity>(e), "component absent");
    world.emplace<Velocity>(e);
    EXPECT_DEATH(world.emplace<Velocity>(e), "already has this component");
    world.destroy(e);
    EXPECT_DEATH(world.emplace<Velocity>(e), "emplace: null or stale entity");
}

} // namespace
