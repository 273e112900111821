#include "test_types.hpp"

#include <ink/ecs/world.hpp>

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using ink::ecs::Entity;
using ink::ecs::EventCursor;
using ink::ecs::World;
using namespace ink::ecs::test;

struct Clock {
    double seconds = 0.0;
    int frame = 0;
};
struct Counter {
    explicit Counter(int start) : value(start) {}
    int value;
};
struct Hit {
    Entity target;
    int damage = 0;
};

TEST(EcsResource, SetGetTryReplaceRemove) {
    World world;
    EXPECT_EQ(world.try_resource<Clock>(), nullptr);
    EXPECT_FALSE(world.has_resource<Clock>());
    Clock& clock = world.set_resource<Clock>(1.5, 3);
    EXPECT_EQ(&world.resource<Clock>(), &clock);
    EXPECT_EQ(world.resource<Clock>().frame, 3);
    world.resource<Clock>().frame = 4;
    const World& cw = world;
    EXPECT_EQ(cw.resource<Clock>().frame, 4);
    EXPECT_EQ(world.set_resource<Counter>(10).value, 10); // non-aggregate constructor
    world.set_resource<Counter>(20);                      // replaces
    EXPECT_EQ(world.resource<Counter>().value, 20);
    EXPECT_TRUE(world.remove_resource<Clock>());
    EXPECT_FALSE(world.remove_resource<Clock>());
    EXPECT_EQ(cw.try_resource<Clock>(), nullptr);
}

TEST(EcsResourceDeathTest, MissingResourceIsAnError) {
    World world;
    EXPECT_DEATH((void)world.resource<Clock>(), "resource: not set");
}

TEST(EcsEvents, SendReadAndFrameEnd) {
    World world;
    auto& hits = world.events<Hit>();
    EXPECT_TRUE(hits.empty());
    world.send(Hit{ink::ecs::NULL_ENTITY, 3});
    hits.emplace(Hit{ink::ecs::NULL_ENTITY, 4});
    ASSERT_EQ(hits.read().size(), 2u);
    EXPECT_EQ(hits.read()[0].damage, 3);
    EXPECT_EQ(hits.read()[1].damage, 4);
    world.update_events(); // frame end
    EXPECT_TRUE(hits.read().empty());
    ASSERT_EQ(hits.previous().size(), 2u);
    world.update_events();
    EXPECT_TRUE(hits.previous().empty()); // dropped after one more frame
    EXPECT_EQ(&world.events<Hit>(), &hits);
}

TEST(EcsEvents, CursorReadsEachEventOnceAcrossFrames) {
    World world;
    auto& hits = world.events<Hit>();
    EventCursor early; // a reader that runs before the sender in the frame
    std::vector<int> got;
    const auto take = [&](const Hit& h) { got.push_back(h.damage); };

    hits.send({ink::ecs::NULL_ENTITY, 1});
    EXPECT_EQ(hits.read(early, take), 1u);
    hits.send({ink::ecs::NULL_ENTITY, 2});
    world.update_events();
    hits.send({ink::ecs::NULL_ENTITY, 3});
    EXPECT_EQ(hits.read(early, take), 2u); // 2 from last frame, 3 from this one
    EXPECT_EQ(hits.read(early, take), 0u);
    EXPECT_EQ(got, (std::vector<int>{1, 2, 3}));

    EventCursor late;
    world.update_events();
    world.update_events(); // two frame ends: everything so far dropped
    hits.send({ink::ecs::NULL_ENTITY, 4});
    got.clear();
    EXPECT_EQ(hits.read(late, take), 1u);
    EXPECT_EQ(got, (std::vector<int>{4}));
    hits.clear();
    EXPECT_EQ(hits.read(late, take), 0u);
    hits.send({ink::ecs::NULL_ENTITY, 5});
    EXPECT_EQ(hits.read(late, take), 1u);
}

TEST(EcsHooks, AddedRunsAfterAndRemovedBeforeWithTheComponentReadable) {
    World world;
    std::vector<std::string> log;
    world.on_added<Label>([&](World& w, Entity e) { log.push_back("+" + w.get<Label>(e).text); });
    world.on_removed<Label>([&](World& w, Entity e) { log.push_back("-" + w.get<Label>(e).text); });
    world.on_added<Label>([&](World&, Entity) { log.push_back("second hook"); });
    const Entity a = world.create();
    const Entity b = world.create();
    world.emplace<Label>(a, "a");
    world.emplace<Label>(b, "b");
    world.emplace_or_replace<Label>(b, "b2"); // a replacement is not an add
    world.remove<Label>(a);
    world.destroy(b);              // destroy runs removal hooks too
    world.destroy(world.create()); // no Label: no hook
    EXPECT_EQ(log,
              (std::vector<std::string>{"+a", "second hook", "+b", "second hook", "-a", "-b2"}));
}

TEST(EcsHooks, HooksMayChangeOtherComponentsAndEntities) {
    World world;
    // A renderer-like pair: create a GPU-side record on add, release it on remove.
    int live_records = 0;
    world.on_added<Position>([&](World& w, Entity e) {
        ++live_records;
        w.emplace<Health>(e, 1);
    });
    world.on_removed<Position>([&](World& w, Entity e) {
        --live_records;
        w.remove<Health>(e);
    });
    std::vector<Entity> es;
    for (int i = 0; i < 10; ++i) {
        es.push_back(world.create());
        world.emplace<Position>(es.back());
    }
    EXPECT_EQ(live_records, 10);
    EXPECT_EQ(world.count<Health>(), 10u);
    for (int i = 0; i < 5; ++i) {
        world.destroy(es[i]);
    }
    world.remove<Position>(es[5]);
    EXPECT_EQ(live_records, 4);
    EXPECT_EQ(world.count<Health>(), 4u);
}

TEST(EcsHooks, AHookThatReaddsDuringDestroyCannotResurrectComponents) {
    World world;
    (void)world.storage<Velocity>(); // Velocity's pool first: destroy() clears it before Position's
    world.on_removed<Position>([](World& w, Entity e) {
        if (!w.has<Velocity>(e)) {
            w.emplace<Velocity>(e); // misguided: adds during destroy
        }
    });
    const Entity e = world.create();
    world.emplace<Position>(e);
    world.emplace<Velocity>(e);
    world.destroy(e);
    EXPECT_FALSE(world.valid(e));
    EXPECT_EQ(world.count<Velocity>(), 0u);
    EXPECT_EQ(world.count<Position>(), 0u);
    EXPECT_EQ(world.view<Velocity>().count(), 0u);
}

} // namespace
