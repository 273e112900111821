#include "test_types.hpp"

#include <ink/ecs/world.hpp>

#include <gtest/gtest.h>

#include <unordered_set>
#include <vector>

namespace {

using ink::ecs::Entity;
using ink::ecs::World;
using namespace ink::ecs::test;

TEST(EcsEntity, PacksIndexAndVersionIn32Bits) {
    static_assert(sizeof(Entity) == 4);
    const Entity e = Entity::make(12345, 678);
    EXPECT_EQ(e.index(), 12345u);
    EXPECT_EQ(e.version(), 678u);
    EXPECT_EQ(e, Entity::make(12345, 678));
    EXPECT_NE(e, Entity::make(12345, 679));
    EXPECT_TRUE(ink::ecs::NULL_ENTITY.is_null());
    EXPECT_EQ(Entity{}, ink::ecs::NULL_ENTITY);
    EXPECT_FALSE(e.is_null());
}

TEST(EcsEntity, NullIsNeverValid) {
    World world;
    const Entity e = world.create();
    EXPECT_FALSE(world.valid(ink::ecs::NULL_ENTITY));
    EXPECT_TRUE(world.valid(e));
    EXPECT_FALSE(world.has<Position>(ink::ecs::NULL_ENTITY));
    EXPECT_EQ(world.try_get<Position>(ink::ecs::NULL_ENTITY), nullptr);
}

TEST(EcsEntity, CreateDestroyCountsAlive) {
    World world;
    std::vector<Entity> es;
    for (int i = 0; i < 10; ++i) {
        es.push_back(world.create());
    }
    EXPECT_EQ(world.size(), 10u);
    world.destroy(es[3]);
    world.destroy(es[7]);
    EXPECT_EQ(world.size(), 8u);
    EXPECT_FALSE(world.valid(es[3]));
    EXPECT_TRUE(world.valid(es[4]));
    std::size_t seen = 0;
    world.each_entity([&](Entity e) {
        EXPECT_TRUE(world.valid(e));
        ++seen;
    });
    EXPECT_EQ(seen, 8u);
}

TEST(EcsEntity, RecycledIndexGetsNewVersionAndOldHandleIsStale) {
    World world;
    const Entity old = world.create();
    world.emplace<Position>(old, 1.0f, 2.0f);
    world.destroy(old);
    const Entity fresh = world.create();
    ASSERT_EQ(fresh.index(), old.index()); // the index is recycled
    EXPECT_EQ(fresh.version(), old.version() + 1);
    EXPECT_FALSE(world.valid(old));
    EXPECT_TRUE(world.valid(fresh));
    world.emplace<Position>(fresh, 5.0f, 6.0f);
    // The stale handle sees nothing, not the new entity's data.
    EXPECT_FALSE(world.has<Position>(old));
    EXPECT_EQ(world.try_get<Position>(old), nullptr);
    EXPECT_FALSE(world.remove<Position>(old));
    EXPECT_FLOAT_EQ(world.get<Position>(fresh).x, 5.0f);
}

TEST(EcsEntity, VersionWrapsAroundAfter4096Recycles) {
    World world;
    Entity e = world.create();
    const Entity first = e;
    for (std::uint32_t i = 0; i < Entity::VERSION_MASK; ++i) {
        world.destroy(e);
        const Entity next = world.create();
        ASSERT_EQ(next.index(), first.index());
        ASSERT_EQ(next.version(), (e.version() + 1) & Entity::VERSION_MASK);
        ASSERT_FALSE(world.valid(e));
        e = next;
    }
    EXPECT_EQ(e.version(), Entity::VERSION_MASK); // 4095: the last version before wrapping
    world.destroy(e);
    const Entity wrapped = world.create();
    EXPECT_EQ(wrapped.version(), 0u);
    EXPECT_EQ(wrapped.index(), first.index());
    EXPECT_FALSE(world.valid(e));
    EXPECT_TRUE(world.valid(wrapped));
    // The documented limit: a handle exactly 4096 generations old aliases again.
    EXPECT_EQ(wrapped, first);
}

TEST(EcsEntity, FreeListIsLastInFirstOut) {
    World world;
    const Entity a = world.create();
    const Entity b = world.create();
    const Entity c = world.create();
    world.destroy(a);
    world.destroy(c);
    EXPECT_EQ(world.create().index(), c.index());
    EXPECT_EQ(world.create().index(), a.index());
    EXPECT_EQ(world.create().index(), 3u);
    EXPECT_TRUE(world.valid(b));
}

TEST(EcsEntity, ClearDestroysEverything) {
    World world;
    std::vector<Entity> es;
    for (int i = 0; i < 100; ++i) {
        es.push_back(world.create());
        world.emplace<Label>(es.back(), std::string(40, 'x'));
    }
    world.clear();
    EXPECT_EQ(world.size(), 0u);
    EXPECT_EQ(world.count<Label>(), 0u);
    for (Entity e : es) {
        EXPECT_FALSE(world.valid(e));
    }
}

TEST(EcsEntity, OneMillionEntities) {
    World world;
    constexpr std::uint32_t N = 1'000'000;
    std::vector<Entity> es;
    es.reserve(N);
    for (std::uint32_t i = 0; i < N; ++i) {
        const Entity e = world.create();
        world.emplace<Position>(e, static_cast<float>(i), 0.0f);
        if (i % 2 == 0) {
            world.emplace<Velocity>(e, 1.0f, 0.0f);
        }
        es.push_back(e);
    }
    EXPECT_EQ(world.size(), N);
    EXPECT_EQ(world.count<Position>(), N);
    EXPECT_EQ(world.count<Velocity>(), N / 2);
    std::size_t moved = 0;
    world.view<Position, const Velocity>().each([&](Position& p, const Velocity& v) {
        p.x += v.dx;
        ++moved;
    });
    EXPECT_EQ(moved, N / 2);
    EXPECT_FLOAT_EQ(world.get<Position>(es[999'998]).x, 999'999.0f);
    EXPECT_FLOAT_EQ(world.get<Position>(es[999'999]).x, 999'999.0f);
    for (std::uint32_t i = 0; i < N; i += 2) {
        world.destroy(es[i]);
    }
    EXPECT_EQ(world.size(), N / 2);
    EXPECT_EQ(world.count<Velocity>(), 0u);
    EXPECT_EQ(world.view<const Position>().count(), N / 2);
    for (std::uint32_t i = 1; i < N; i += 2) {
        ASSERT_FLOAT_EQ(world.get<Position>(es[i]).x, static_cast<float>(i));
    }
    // Recreating reuses the freed indices with bumped versions.
    std::unordered_set<std::uint32_t> indices;
    for (std::uint32_t i = 0; i < N / 2; ++i) {
        const Entity e = world.create();
        ASSERT_EQ(e.version(), 1u);
        indices.insert(e.index());
    }
    EXPECT_EQ(indices.size(), N / 2);
    EXPECT_EQ(world.size(), N);
}

TEST(EcsEntityDeathTest, DestroyingAStaleHandleIsAnError) {
    World world;
    const Entity e = world.create();
    world.destroy(e);
    EXPECT_DEATH(world.destroy(e), "destroy: null or stale entity");
    EXPECT_DEATH(world.destroy(ink::ecs::NULL_ENTITY), "destroy: null or stale entity");
}

TEST(EcsEntityDeathTest, CreatingPastTheLimitIsAnError) {
    World world;
    for (std::uint32_t i = 0; i < Entity::MAX_ENTITIES; ++i) {
        (void)world.create();
    }
    EXPECT_EQ(world.size(), Entity::MAX_ENTITIES);
    EXPECT_DEATH((void)world.create(), "too many entities");
}

} // namespace
