// Change ticks: Added / Changed since a system last ran.

#include "test_types.hpp"

#include <ink/ecs/world.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace {

using ink::ecs::Entity;
using ink::ecs::Tick;
using ink::ecs::World;
using namespace ink::ecs::test;

std::vector<Entity> changed_positions(World& world) {
    std::vector<Entity> out;
    world.view<const Position>(ink::ecs::changed<Position>).each([&](Entity e, const Position&) {
        out.push_back(e);
    });
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<Entity> added_positions(World& world) {
    std::vector<Entity> out;
    world.view<const Position>(ink::ecs::added<Position>).each([&](Entity e, const Position&) {
        out.push_back(e);
    });
    std::sort(out.begin(), out.end());
    return out;
}

TEST(EcsChangeTracking, TickAdvancesPerSystemRun) {
    World world;
    Tick last = 0;
    const Tick t0 = world.change_tick();
    Tick seen_inside = 0;
    world.run_system(last, [&](World& w) {
        seen_inside = w.last_run();
        EXPECT_EQ(w.change_tick(), t0);
    });
    EXPECT_EQ(seen_inside, 0u); // never ran before
    EXPECT_EQ(last, t0);
    EXPECT_EQ(world.change_tick(), t0 + 1);
    world.run_system(last, [&](World& w) { seen_inside = w.last_run(); });
    EXPECT_EQ(seen_inside, t0);
    EXPECT_EQ(world.last_run(), 0u); // restored outside systems
}

TEST(EcsChangeTracking, AddedAndChangedSinceTheSystemLastRan) {
    World world;
    const Entity a = world.create();
    const Entity b = world.create();
    const Entity c = world.create();
    world.emplace<Position>(a);
    world.emplace<Position>(b);

    Tick last = 0;
    std::vector<Entity> added;
    std::vector<Entity> changed;
    const auto system = [&](World& w) {
        added = added_positions(w);
        changed = changed_positions(w);
    };

    world.run_system(last, system); // first run: everything is new
    EXPECT_EQ(added, (std::vector<Entity>{a, b}));
    EXPECT_EQ(changed, (std::vector<Entity>{a, b}));

    world.run_system(last, system); // nothing happened since
    EXPECT_TRUE(added.empty());
    EXPECT_TRUE(changed.empty());

    world.patch<Position>(a).x = 1.0f; // changed, not added
    world.emplace<Position>(c);        // added (and so changed)
    world.get<Position>(b).x = 2.0f;   // get() records nothing: documented
    world.run_system(last, system);
    EXPECT_EQ(added, (std::vector<Entity>{c}));
    EXPECT_EQ(changed, (std::vector<Entity>{a, c}));

    world.emplace_or_replace<Position>(b, 3.0f, 0.0f); // replace: changed, not added
    world.mark_changed<Position>(c);
    world.run_system(last, system);
    EXPECT_TRUE(added.empty());
    EXPECT_EQ(changed, (std::vector<Entity>{b, c}));

    world.remove<Position>(a);
    world.emplace<Position>(a); // re-added: added again
    world.run_system(last, system);
    EXPECT_EQ(added, (std::vector<Entity>{a}));
}

TEST(EcsChangeTracking, EachSystemSeesChangesSinceItsOwnLastRun) {
    World world;
    const Entity e = world.create();
    world.emplace<Health>(e, 10);
    Tick writer_last = 0;
    Tick early_last = 0;
    Tick late_last = 0;
    int early_seen = 0;
    int late_seen = 0;
    const auto count_changed = [](World& w) {
        return static_cast<int>(w.view<const Health>(ink::ecs::changed<Health>).count());
    };
    const auto frame = [&](bool write) {
        world.run_system(early_last, [&](World& w) { early_seen = count_changed(w); });
        world.run_system(writer_last, [&](World& w) {
            if (write) {
                w.patch<Health>(e).value -= 1;
            }
        });
        world.run_system(late_last, [&](World& w) { late_seen = count_changed(w); });
    };
    frame(false); // first frame: both readers see the initial add
    EXPECT_EQ(early_seen, 1);
    EXPECT_EQ(late_seen, 1);
    frame(true); // the late reader sees the write this frame, the early one next frame
    EXPECT_EQ(early_seen, 0);
    EXPECT_EQ(late_seen, 1);
    frame(false);
    EXPECT_EQ(early_seen, 1);
    EXPECT_EQ(late_seen, 0);
    frame(false);
    EXPECT_EQ(early_seen, 0);
    EXPECT_EQ(late_seen, 0);
}

TEST(EcsChangeTracking, NonConstViewAccessMarksChangedConstDoesNot) {
    World world;
    for (int i = 0; i < 4; ++i) {
        const Entity e = world.create();
        world.emplace<Position>(e);
        world.emplace<Velocity>(e, 1.0f, 0.0f);
    }
    Tick last = 0;
    world.run_system(last, [](World&) {});
    world.view<const Position, const Velocity>().each([](const Position&, const Velocity&) {});
    EXPECT_EQ(world.view<const Position>(ink::ecs::changed_since<Position>(last)).count(), 0u);
    world.view<Position, const Velocity>().each(
        [](Position& p, const Velocity& v) { p.x += v.dx; });
    EXPECT_EQ(world.view<const Position>(ink::ecs::changed_since<Position>(last)).count(), 4u);
    EXPECT_EQ(world.view<const Velocity>(ink::ecs::changed_since<Velocity>(last)).count(), 0u);
    // count() never marks.
    EXPECT_EQ(world.view<Velocity>().count(), 4u);
    EXPECT_EQ(world.view<const Velocity>(ink::ecs::changed_since<Velocity>(last)).count(), 0u);
}

TEST(EcsChangeTracking, FiltersCombineWithComponentsAndExclusions) {
    World world;
    std::vector<Entity> es;
    for (int i = 0; i < 6; ++i) {
        es.push_back(world.create());
        world.emplace<Position>(es.back());
        if (i % 2 == 0) {
            world.emplace<Velocity>(es.back());
        }
    }
    world.emplace<Frozen>(es[4]);
    const Tick since = world.change_tick();
    world.increment_change_tick();
    for (int i : {0, 1, 4, 5}) {
        world.mark_changed<Position>(es[i]);
    }
    std::vector<Entity> got;
    world.view<const Velocity>(ink::ecs::changed_since<Position>(since), ink::ecs::exclude<Frozen>)
        .each([&](Entity e, const Velocity&) { got.push_back(e); });
    EXPECT_EQ(got, (std::vector<Entity>{es[0]}));
    EXPECT_TRUE(world.is_changed_since<Position>(es[1], since));
    EXPECT_FALSE(world.is_changed_since<Position>(es[2], since));
    EXPECT_FALSE(world.is_added_since<Position>(es[1], since));
    EXPECT_FALSE(world.is_changed_since<Health>(es[1], since)); // absent
}

TEST(EcsChangeTracking, CorrectAcrossTickWrapAround) {
    World world;
    world.set_change_tick(0xffffffffu - 5);
    const Entity a = world.create();
    const Entity b = world.create();
    world.emplace<Position>(a);
    world.emplace<Position>(b);
    Tick last = 0;
    std::vector<Entity> changed;
    const auto system = [&](World& w) { changed = changed_positions(w); };
    world.run_system(last, system);
    EXPECT_EQ(changed.size(), 2u);
    for (int i = 0; i < 10; ++i) { // crosses 2^32 (and skips tick 0)
        world.run_system(last, system);
        EXPECT_TRUE(changed.empty()) << i;
        EXPECT_NE(world.change_tick(), 0u);
    }
    EXPECT_LT(world.change_tick(), 100u);
    world.patch<Position>(b);
    world.run_system(last, system);
    EXPECT_EQ(changed, (std::vector<Entity>{b}));
}

TEST(EcsChangeTracking, OldTicksAreClampedSoTheyNeverLookNew) {
    World world;
    const Entity e = world.create();
    world.emplace<Position>(e);
    const Tick added_at = world.added_tick<Position>(e);
    // Advance a little more than a full 2^32 wrap in steps, checking after each as the
    // periodic check would. Unclamped, e's tick would now be ~1000 ticks old and look new.
    world.set_change_tick(added_at + ink::ecs::MAX_TICK_AGE + 1000);
    world.check_change_ticks();
    EXPECT_EQ(world.changed_tick<Position>(e), world.change_tick() - ink::ecs::MAX_TICK_AGE);
    for (int step = 0; step < 2; ++step) { // the check runs at least every CHECK_INTERVAL
        world.set_change_tick(world.change_tick() + World::CHECK_INTERVAL);
        world.check_change_ticks();
        EXPECT_EQ(world.changed_tick<Position>(e), world.change_tick() - ink::ecs::MAX_TICK_AGE);
    }
    EXPECT_LT(static_cast<Tick>(world.change_tick() - added_at), 5000u); // wrapped
    Tick last = world.change_tick() - 5000; // a system that ran 5000 ticks ago
    int seen = -1;
    world.run_system(last, [&](World& w) {
        seen = static_cast<int>(w.view<const Position>(ink::ecs::changed<Position>).count());
    });
    EXPECT_EQ(seen, 0);

    // The periodic check runs by itself once CHECK_INTERVAL ticks passed since the last one.
    world.set_change_tick(1);
    world.check_change_ticks();
    const Entity f = world.create();
    world.emplace<Position>(f);
    world.set_change_tick(ink::ecs::MAX_TICK_AGE + 10); // f's tick is just over the age limit
    const Tick before = world.changed_tick<Position>(f);
    world.increment_change_tick();
    EXPECT_NE(world.changed_tick<Position>(f), before);
    EXPECT_EQ(world.changed_tick<Position>(f), world.change_tick() - ink::ecs::MAX_TICK_AGE);
}

} // namespace
