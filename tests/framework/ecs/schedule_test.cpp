#include "test_types.hpp"

#include <ink/ecs/schedule.hpp>
#include <ink/ecs/world.hpp>

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using ink::ecs::Entity;
using ink::ecs::Schedule;
using ink::ecs::Stage;
using ink::ecs::World;
using namespace ink::ecs::test;

struct Trace {
    std::vector<std::string> calls;
};

ink::ecs::System record(std::string name) {
    return [name](World& w) { w.resource<Trace>().calls.push_back(name); };
}

struct CountingSystem { // systems may be objects
    int* runs;
    void operator()(World&) const { ++*runs; }
};

TEST(EcsSchedule, StagesRunInOrderAndFixedUpdateRunsStepCountTimes) {
    World world;
    world.set_resource<Trace>();
    Schedule schedule;
    // Added out of order on purpose.
    schedule.add_system(Stage::Render, "render", record("render"));
    schedule.add_system(Stage::Update, "update", record("update"));
    schedule.add_system(Stage::FixedUpdate, "physics", record("physics"));
    schedule.add_system(Stage::PostUpdate, "post", record("post"));
    schedule.add_system(Stage::Input, "input", record("input"));
    schedule.add_system(Stage::RenderPrepare, "prepare", record("prepare"));
    schedule.add_system(Stage::Startup, "startup", record("startup"));
    schedule.run_startup(world);
    schedule.run_frame(world, 3);
    EXPECT_EQ(world.resource<Trace>().calls,
              (std::vector<std::string>{"startup", "input", "physics", "physics", "physics",
                                        "update", "post", "prepare", "render"}));
    world.resource<Trace>().calls.clear();
    schedule.run_frame(world, 0); // startup does not run again; no fixed step this frame
    EXPECT_EQ(world.resource<Trace>().calls,
              (std::vector<std::string>{"input", "update", "post", "prepare", "render"}));
    EXPECT_EQ(schedule.size(), 7u);
}

TEST(EcsSchedule, FixedStepCountComesFromTheCaller) {
    World world;
    Schedule schedule;
    int steps = 0;
    int frames = 0;
    schedule.add_system(Stage::FixedUpdate, "step", CountingSystem{&steps});
    schedule.add_system(Stage::Update, "frame", CountingSystem{&frames});
    const int counts[] = {0, 1, 5, 2, 0};
    int total = 0;
    for (int n : counts) {
        schedule.run_frame(world, n);
        total += n;
        EXPECT_EQ(steps, total);
    }
    EXPECT_EQ(frames, 5);
}

TEST(EcsSchedule, StartupRunsOnceEvenWithoutRunStartupAndForLateSystems) {
    World world;
    world.set_resource<Trace>();
    Schedule schedule;
    schedule.add_system(Stage::Startup, "a", record("a"));
    schedule.run_frame(world, 0); // runs pending startup systems first
    schedule.add_system(Stage::Startup, "b", record("b"));
    schedule.run_startup(world);
    schedule.run_startup(world);
    schedule.run_frame(world, 0);
    EXPECT_EQ(world.resource<Trace>().calls, (std::vector<std::string>{"a", "b"}));
}

TEST(EcsSchedule, BeforeAndAfterOrderSystemsWithinAStage) {
    World world;
    world.set_resource<Trace>();
    Schedule schedule;
    schedule.add_system(Stage::Update, "animate", record("animate"), ink::ecs::after({"move"}));
    schedule.add_system(Stage::Update, "move", record("move"), ink::ecs::after({"ai"}));
    schedule.add_system(Stage::Update, "ai", record("ai"));
    schedule.add_system(Stage::Update, "audio", record("audio"));
    schedule.add_system(Stage::Update, "camera", record("camera"),
                        ink::ecs::Ordering{.before = {"animate"}, .after = {"move"}});
    schedule.add_system(Stage::Update, "input_map", record("input_map"),
                        ink::ecs::before({"ai", "audio"}));
    ASSERT_TRUE(schedule.build().ok());
    // Constraints hold; unconstrained systems keep insertion order among themselves.
    const std::vector<std::string> expected{"input_map", "ai",     "move",
                                            "audio",     "camera", "animate"};
    EXPECT_EQ(schedule.order(Stage::Update), expected);
    schedule.run_frame(world, 0);
    EXPECT_EQ(world.resource<Trace>().calls, expected);
}

TEST(EcsSchedule, OrderingCycleIsDetectedAndNamed) {
    Schedule schedule;
    schedule.add_system(
        Stage::Update, "a", [](World&) {}, ink::ecs::after({"c"}));
    schedule.add_system(
        Stage::Update, "b", [](World&) {}, ink::ecs::after({"a"}));
    schedule.add_system(
        Stage::Update, "c", [](World&) {}, ink::ecs::after({"b"}));
    schedule.add_system(Stage::Update, "free", [](World&) {});
    const auto built = schedule.build();
    ASSERT_FALSE(built.ok());
    EXPECT_EQ(built.error().kind, ink::ErrorKind::InvalidInput);
    const std::string& msg = built.error().message;
    EXPECT_NE(msg.find("ordering cycle in stage update"), std::string::npos) << msg;
    for (const char* name : {"a", "b", "c"}) {
        EXPECT_NE(msg.find(name), std::string::npos) << msg;
    }
    EXPECT_NE(msg.find("a -> b -> c -> a"), std::string::npos) << msg;
    EXPECT_TRUE(schedule.order(Stage::Update).empty());
}

TEST(EcsSchedule, SelfCycleAndUnknownAndCrossStageNamesAreRejected) {
    {
        Schedule schedule;
        schedule.add_system(
            Stage::Update, "self", [](World&) {}, ink::ecs::before({"self"}));
        const auto built = schedule.build();
        ASSERT_FALSE(built.ok());
        EXPECT_NE(built.error().message.find("self -> self"), std::string::npos);
    }
    {
        Schedule schedule;
        schedule.add_system(
            Stage::Update, "x", [](World&) {}, ink::ecs::after({"typo"}));
        const auto built = schedule.build();
        ASSERT_FALSE(built.ok());
        EXPECT_NE(built.error().message.find("unknown system 'typo'"), std::string::npos);
    }
    {
        Schedule schedule;
        schedule.add_system(Stage::Render, "draw", [](World&) {});
        schedule.add_system(
            Stage::Update, "x", [](World&) {}, ink::ecs::before({"draw"}));
        const auto built = schedule.build();
        ASSERT_FALSE(built.ok());
        EXPECT_NE(built.error().message.find("in stage render"), std::string::npos);
    }
}

TEST(EcsScheduleDeathTest, RunningAnInvalidScheduleOrDuplicateNamesAbort) {
    Schedule schedule;
    schedule.add_system(
        Stage::Update, "a", [](World&) {}, ink::ecs::after({"a"}));
    World world;
    EXPECT_DEATH(schedule.run_frame(world, 1), "schedule ordering is invalid");
    EXPECT_DEATH(schedule.add_system(Stage::Render, "a", [](World&) {}), "duplicate system name");
}

TEST(EcsSchedule, EachSystemTracksItsOwnLastRun) {
    World world;
    const Entity e = world.create();
    world.emplace<Health>(e, 3);
    Schedule schedule;
    std::vector<int> seen_by_reader;
    schedule.add_system(Stage::FixedUpdate, "damage",
                        [e](World& w) { w.patch<Health>(e).value--; });
    schedule.add_system(Stage::Update, "reader", [&](World& w) {
        seen_by_reader.push_back(
            static_cast<int>(w.view<const Health>(ink::ecs::changed<Health>).count()));
    });
    schedule.run_frame(world, 0); // first run: sees the add
    schedule.run_frame(world, 0); // nothing changed
    schedule.run_frame(world, 2); // two damage steps: one changed entity
    schedule.run_frame(world, 0);
    EXPECT_EQ(seen_by_reader, (std::vector<int>{1, 0, 1, 0}));
    EXPECT_EQ(world.get<Health>(e).value, 1);
    EXPECT_NE(schedule.last_run("reader"), 0u);
    EXPECT_LT(schedule.last_run("damage"), schedule.last_run("reader"));
}

TEST(EcsSchedule, EventsAreClearedAtFrameEnd) {
    struct Jump {
        int strength = 0;
    };
    World world;
    Schedule schedule;
    int read_this_frame = -1;
    int read_by_cursor = 0;
    ink::ecs::EventCursor cursor;
    // The early reader runs before the sender: it gets the events one frame later via a cursor.
    schedule.add_system(Stage::Input, "early_reader", [&](World& w) {
        read_by_cursor += static_cast<int>(w.events<Jump>().read(cursor, [](const Jump&) {}));
    });
    schedule.add_system(Stage::Update, "sender", [](World& w) { w.send(Jump{2}); });
    schedule.add_system(Stage::Render, "reader", [&](World& w) {
        read_this_frame = static_cast<int>(w.events<Jump>().read().size());
    });
    schedule.run_frame(world, 0);
    EXPECT_EQ(read_this_frame, 1);
    EXPECT_EQ(read_by_cursor, 0);
    EXPECT_TRUE(world.events<Jump>().read().empty()); // cleared at frame end
    schedule.run_frame(world, 0);
    EXPECT_EQ(read_this_frame, 1); // only this frame's event
    EXPECT_EQ(read_by_cursor, 1);
}

} // namespace
