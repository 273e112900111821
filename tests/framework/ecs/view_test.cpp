#include "test_types.hpp"

#include <ink/ecs/world.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <type_traits>
#include <vector>

namespace {

using ink::ecs::Entity;
using ink::ecs::World;
using namespace ink::ecs::test;

struct Fixture : ::testing::Test {
    // e0: P V   e1: P   e2: P V H   e3: V H   e4: P V Frozen
    void SetUp() override {
        for (int i = 0; i < 5; ++i) {
            e.push_back(world.create());
        }
        for (int i : {0, 1, 2, 4}) {
            world.emplace<Position>(e[i], static_cast<float>(i), 0.0f);
        }
        for (int i : {0, 2, 3, 4}) {
            world.emplace<Velocity>(e[i], 1.0f, 2.0f);
        }
        world.emplace<Health>(e[2], 50);
        world.emplace<Health>(e[3], 60);
        world.emplace<Frozen>(e[4]);
    }
    std::vector<Entity> collect(auto&& view) {
        std::vector<Entity> out;
        view.each([&](Entity x, const auto&...) { out.push_back(x); });
        std::sort(out.begin(), out.end());
        return out;
    }
    World world;
    std::vector<Entity> e;
};

using EcsView = Fixture;

TEST_F(EcsView, SingleComponent) {
    EXPECT_EQ(collect(world.view<Position>()), (std::vector<Entity>{e[0], e[1], e[2], e[4]}));
}

TEST_F(EcsView, TwoComponentsIntersect) {
    EXPECT_EQ(collect(world.view<Position, Velocity>()), (std::vector<Entity>{e[0], e[2], e[4]}));
    EXPECT_EQ(collect(world.view<Velocity, Position>()), (std::vector<Entity>{e[0], e[2], e[4]}));
    EXPECT_EQ(collect(world.view<Position, Velocity, Health>()), (std::vector<Entity>{e[2]}));
}

TEST_F(EcsView, EachWithAndWithoutEntityWritesThrough) {
    world.view<Position, const Velocity>().each([](Position& p, const Velocity& v) {
        p.x += v.dx;
        p.y += v.dy;
    });
    world.view<Position>().each([&](Entity x, Position& p) {
        if (x == e[1]) {
            p.y = -1.0f;
        }
    });
    EXPECT_FLOAT_EQ(world.get<Position>(e[0]).x, 1.0f);
    EXPECT_FLOAT_EQ(world.get<Position>(e[2]).x, 3.0f);
    EXPECT_FLOAT_EQ(world.get<Position>(e[2]).y, 2.0f);
    EXPECT_FLOAT_EQ(world.get<Position>(e[1]).x, 1.0f); // no Velocity: unchanged
    EXPECT_FLOAT_EQ(world.get<Position>(e[1]).y, -1.0f);
}

TEST_F(EcsView, Exclusions) {
    EXPECT_EQ(collect(world.view<Position, Velocity>(ink::ecs::exclude<Frozen>)),
              (std::vector<Entity>{e[0], e[2]}));
    EXPECT_EQ(collect(world.view<Position>(ink::ecs::exclude<Velocity>)),
              (std::vector<Entity>{e[1]}));
    EXPECT_EQ(collect(world.view<Velocity>(ink::ecs::exclude<Health, Frozen>)),
              (std::vector<Entity>{e[0]}));
    struct NeverUsed {};
    EXPECT_EQ(collect(world.view<Health>(ink::ecs::exclude<NeverUsed>)),
              (std::vector<Entity>{e[2], e[3]}));
}

TEST_F(EcsView, ConstWorldGivesConstReferences) {
    const World& cw = world;
    float sum = 0.0f;
    cw.view<Position, Velocity>().each([&](Entity, auto& p, auto& v) {
        static_assert(std::is_const_v<std::remove_reference_t<decltype(p)>>);
        static_assert(std::is_const_v<std::remove_reference_t<decltype(v)>>);
        sum += p.x + v.dx;
    });
    EXPECT_FLOAT_EQ(sum, (0.0f + 2.0f + 4.0f) + 3.0f);
    // A const view over a type nobody ever added is empty (no pool gets created).
    struct Missing {};
    EXPECT_EQ(cw.view<Missing>().count(), 0u);
    EXPECT_EQ(cw.storage<Missing>(), nullptr);
}

TEST_F(EcsView, ConstElementTypesOnAMutableWorld) {
    world.view<const Position, Velocity>().each([](auto& p, auto& v) {
        static_assert(std::is_const_v<std::remove_reference_t<decltype(p)>>);
        static_assert(!std::is_const_v<std::remove_reference_t<decltype(v)>>);
        v.dx = p.x;
    });
    EXPECT_FLOAT_EQ(world.get<Velocity>(e[4]).dx, 4.0f);
}

TEST_F(EcsView, IteratesTheSmallestPool) {
    // Health has 2 entries, Position 4: the Health pool drives, in its packed order.
    std::vector<Entity> order;
    world.view<Position, Health>().each([&](Entity x, Position&, Health&) { order.push_back(x); });
    EXPECT_EQ(order, (std::vector<Entity>{e[2]}));
    EXPECT_EQ((world.view<Position, Health>().size_hint()), 2u);
    EXPECT_EQ((world.view<Position, Velocity>().size_hint()), 4u);
    // Order of a single pool is its packed order, which removal changes (swap-and-pop).
    world.remove<Position>(e[0]);
    order.clear();
    world.view<Position>().each([&](Entity x, Position&) { order.push_back(x); });
    EXPECT_EQ(order, (std::vector<Entity>{e[4], e[1], e[2]}));
}

TEST_F(EcsView, ContainsGetAndCount) {
    auto v = world.view<Position, Velocity>(ink::ecs::exclude<Frozen>);
    EXPECT_TRUE(v.contains(e[0]));
    EXPECT_FALSE(v.contains(e[1]));
    EXPECT_FALSE(v.contains(e[4]));
    EXPECT_EQ(v.count(), 2u);
    EXPECT_FLOAT_EQ(v.get<Velocity>(e[2]).dy, 2.0f);
    v.get<Position>(e[2]).x = 9.0f;
    EXPECT_FLOAT_EQ(world.get<Position>(e[2]).x, 9.0f);
}

TEST_F(EcsView, StaleEntitiesAreNeverVisited) {
    world.destroy(e[2]);
    const Entity fresh = world.create(); // recycles e[2]'s index
    world.emplace<Velocity>(fresh);
    EXPECT_EQ(collect(world.view<Position, Velocity>()), (std::vector<Entity>{e[0], e[4]}));
    EXPECT_EQ(collect(world.view<Velocity>()), (std::vector<Entity>{e[0], e[3], e[4], fresh}));
}

TEST(EcsViewAlignment, AlignedPrefixFollowsPackedOrder) {
    World world;
    std::vector<Entity> es;
    for (int i = 0; i < 3000; ++i) { // several pages
        es.push_back(world.create());
        world.emplace<Position>(es.back());
        world.emplace<Velocity>(es.back());
    }
    const auto& p = world.storage<Position>();
    const auto& v = world.storage<Velocity>();
    EXPECT_EQ(p.aligned_prefix(v), 3000u);
    const Entity extra = world.create();
    world.emplace<Position>(extra); // only in one pool: the prefix stays
    EXPECT_EQ(p.aligned_prefix(v), 3000u);
    world.emplace<Velocity>(extra); // appended to both in step: it grows
    EXPECT_EQ(p.aligned_prefix(v), 3001u);
    world.remove<Velocity>(es[10]); // swap-and-pop in one pool only
    EXPECT_EQ(p.aligned_prefix(v), 10u);
    std::vector<Entity> order(es.rbegin(), es.rend());
    world.storage<Position>().arrange(order);
    EXPECT_EQ(p.aligned_prefix(v), 0u);
}

TEST(EcsViewAlignment, AlignedAndScatteredPoolsIterateAlike) {
    // Same entities and values; in one world the pools share packed order, in the other not.
    World aligned;
    World scattered;
    std::vector<Entity> a;
    std::vector<Entity> b;
    for (int i = 0; i < 2500; ++i) {
        a.push_back(aligned.create());
        b.push_back(scattered.create());
        for (World* w : {&aligned, &scattered}) {
            const Entity e = w == &aligned ? a.back() : b.back();
            w->emplace<Position>(e, static_cast<float>(i), 0.0f);
            w->emplace<Velocity>(e, 1.0f, static_cast<float>(i % 7));
            if (i % 5 == 0) {
                w->emplace<Frozen>(e);
            }
        }
    }
    std::vector<Entity> reversed(b.rbegin(), b.rend());
    scattered.storage<Velocity>().arrange(reversed);
    ASSERT_EQ(aligned.storage<Position>().aligned_prefix(aligned.storage<Velocity>()), 2500u);
    ASSERT_EQ(scattered.storage<Position>().aligned_prefix(scattered.storage<Velocity>()), 0u);
    for (World* w : {&aligned, &scattered}) {
        w->view<Position, const Velocity>(ink::ecs::exclude<Frozen>)
            .each([](Entity, Position& p, const Velocity& v) { p.y += v.dy; });
        std::vector<Entity>& es = w == &aligned ? a : b;
        int removed = 0;
        // Remove as we go: the aligned path hands over to the general one mid-way.
        w->view<Position, Velocity>().each([&](Entity e, Position& p, Velocity&) {
            if (static_cast<int>(p.x) % 3 == 0) {
                w->remove<Velocity>(e);
                ++removed;
            }
        });
        EXPECT_EQ(removed, 834);
        for (int i = 0; i < 2500; ++i) {
            const float expected = i % 5 == 0 ? 0.0f : static_cast<float>(i % 7);
            ASSERT_FLOAT_EQ(w->get<Position>(es[i]).y, expected) << i;
            ASSERT_EQ(w->has<Velocity>(es[i]), i % 3 != 0) << i;
        }
    }
}

} // namespace
