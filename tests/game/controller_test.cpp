// The character controller on small levels built in the test (docs/game.md, "Controller"):
// walls stop it at any speed and step length, stairs are climbed to the platform, a 30 degree
// ramp is climbed and a 60 degree one is not, a drop lands on the floor below.
#include "controller.hpp"
#include "test_levels.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace {

using namespace ink;
using namespace ink::game;
using test::Soup;

constexpr float DT = 1.0f / 64.0f;

struct Extremes {
    float min_y = 1e9f;
    float max_y = -1e9f;
    float max_z = -1e9f;
    float min_z = 1e9f;
    float max_x = -1e9f;
};

// Walks with `intent` for `seconds`, recording extremes of the feet.
Extremes walk(CharacterController& c, const MoveIntent& intent, float seconds, float dt = DT) {
    Extremes r;
    const int steps = static_cast<int>(seconds / dt);
    for (int i = 0; i < steps; ++i) {
        c.step(intent, dt);
        const glm::vec3 p = c.state().feet;
        r.min_y = std::min(r.min_y, p.y);
        r.max_y = std::max(r.max_y, p.y);
        r.min_z = std::min(r.min_z, p.z);
        r.max_z = std::max(r.max_z, p.z);
        r.max_x = std::max(r.max_x, p.x);
    }
    return r;
}

MoveIntent forward(bool run = false) {
    MoveIntent m;
    m.move = {0.0f, 1.0f};
    m.run = run;
    return m;
}

TEST(Controller, StandsOnTheFloorAtSpawn) {
    Soup s;
    s.floor().spawn({0.0f, 0.0f, 0.0f});
    CollisionWorld world(s.level.vertices, s.level.indices);
    CharacterController c(world, ControllerSettings{}, s.level.spawn, 0.0f);
    const Extremes r = walk(c, {}, 2.0f);
    EXPECT_TRUE(c.state().grounded);
    EXPECT_NEAR(c.state().feet.y, 0.0f, 0.02f);
    EXPECT_GT(r.min_y, -0.001f) << "never below the floor";
    EXPECT_NEAR(c.state().feet.x, 0.0f, 1e-5f);
    EXPECT_NEAR(c.state().feet.z, 0.0f, 1e-5f);
}

TEST(Controller, WalkingIntoAWallStopsAtTheWallForAnySpeedAndStep) {
    // A wall 1 m thick whose face is at z = -5; the player walks towards -Z at it.
    Soup s;
    s.floor().add(levelgen::make_box({-20.0f, 0.0f, -6.0f}, {20.0f, 3.0f, -5.0f})).spawn({0, 0, 0});
    CollisionWorld world(s.level.vertices, s.level.indices);
    for (const float speed : {1.0f, 7.0f, 50.0f, 400.0f, 5000.0f}) {
        for (const float dt : {1.0f / 240.0f, 1.0f / 64.0f, 1.0f / 20.0f, 0.25f}) {
            ControllerSettings settings;
            settings.walk_speed = speed;
            settings.ground_accel = 1e9f; // full speed from the first step
            CharacterController c(world, settings, s.level.spawn, 0.0f);
            const Extremes r = walk(c, forward(), std::max(8.0f / speed, 0.5f) + 4 * dt, dt);
            const float face = -5.0f + settings.capsule.radius;
            EXPECT_GE(r.min_z, face - 1e-4f) << "speed " << speed << " dt " << dt;
            EXPECT_NEAR(c.state().feet.z, face, 0.06f)
                << "ends at the wall: speed " << speed << " dt " << dt;
            EXPECT_TRUE(c.state().grounded);
            EXPECT_NEAR(c.state().feet.y, 0.0f, 0.02f);
        }
    }
}

TEST(Controller, SlidesAlongAWallWalkedIntoAtAnAngle) {
    Soup s;
    s.floor().add(levelgen::make_box({-20.0f, 0.0f, -6.0f}, {20.0f, 3.0f, -5.0f})).spawn({0, 0, 0});
    CollisionWorld world(s.level.vertices, s.level.indices);
    CharacterController c(world, ControllerSettings{}, s.level.spawn, 30.0f); // a little left
    walk(c, forward(), 4.0f);
    EXPECT_NEAR(c.state().feet.z, -4.7f, 0.06f);
    EXPECT_LT(c.state().feet.x, -3.0f) << "kept moving along the wall";
}

TEST(Controller, WalkingUpTheStairsEndsOnThePlatformAtItsHeight) {
    // Five 0.25 m steps (0.4 m deep) up to a 1.5 m platform: six risers, rising towards -Z.
    Soup s;
    s.floor()
        .add(levelgen::make_stairs(5, 0.25f, 0.4f, 2.4f), {0.0f, 0.0f, -2.0f}, 90.0f)
        .add(levelgen::make_box({-3.0f, 0.0f, -40.0f}, {3.0f, 1.5f, -4.0f}))
        .spawn({0.0f, 0.0f, 0.0f});
    CollisionWorld world(s.level.vertices, s.level.indices);
    for (const bool run : {false, true}) {
        CharacterController c(world, ControllerSettings{}, s.level.spawn, 0.0f);
        const Extremes r = walk(c, forward(run), 3.0f);
        EXPECT_LT(c.state().feet.z, -4.5f) << "on the platform (run " << run << ")";
        EXPECT_NEAR(c.state().feet.y, 1.5f, 0.02f) << "at its height";
        EXPECT_TRUE(c.state().grounded);
        EXPECT_LE(r.max_y, 1.5f + 0.4f) << "no flying over the stairs";
        // And back down, staying on the steps (snapped to each, never airborne for long).
        c.look(180.0f, 0.0f);
        int airborne = 0;
        for (int i = 0; i < 256; ++i) {
            c.step(forward(run), DT);
            airborne += c.state().grounded ? 0 : 1;
        }
        EXPECT_GT(c.state().feet.z, 0.0f);
        EXPECT_NEAR(c.state().feet.y, 0.0f, 0.02f);
        EXPECT_LE(airborne, 2) << "walked down, not fell down";
    }
}

TEST(Controller, AStepHigherThanStepHeightNeedsAJump) {
    Soup s;
    s.floor().add(levelgen::make_box({-3.0f, 0.0f, -30.0f}, {3.0f, 0.5f, -2.0f})).spawn({0, 0, 0});
    CollisionWorld world(s.level.vertices, s.level.indices);
    CharacterController c(world, ControllerSettings{}, s.level.spawn, 0.0f);
    walk(c, forward(), 2.0f);
    EXPECT_NEAR(c.state().feet.y, 0.0f, 0.02f) << "0.5 m is not a step";
    EXPECT_NEAR(c.state().feet.z, -1.7f, 0.06f);
    MoveIntent jump = forward();
    jump.jump = true;
    walk(c, jump, 0.1f);
    walk(c, forward(), 1.5f);
    EXPECT_NEAR(c.state().feet.y, 0.5f, 0.02f) << "a jump gets on top";
    EXPECT_TRUE(c.state().grounded);
}

TEST(Controller, TheThirtyDegreeRampIsClimbedAndTheSixtyDegreeOneIsNot) {
    for (const float degrees : {30.0f, 60.0f}) {
        const float rise = 2.0f;
        Soup s;
        s.floor()
            .add(test::ramp(degrees, rise), {0.0f, 0.0f, -1.0f}, test::RAMP_TOWARDS_MINUS_Z)
            .spawn({0.0f, 0.0f, 0.0f});
        CollisionWorld world(s.level.vertices, s.level.indices);
        for (const bool run : {false, true}) {
            CharacterController c(world, ControllerSettings{}, s.level.spawn, 0.0f);
            const Extremes r = walk(c, forward(run), 4.0f);
            if (degrees < 45.0f) {
                EXPECT_GT(r.max_y, rise - 0.05f) << degrees << " degrees: climbed to the top";
            } else {
                EXPECT_LT(r.max_y, 0.3f) << degrees << " degrees: not climbed";
                EXPECT_GT(c.state().feet.z, -1.5f) << "stopped at its foot";
            }
        }
    }
}

TEST(Controller, WalkingOffThePlatformLandsOnTheFloorNeverUnderIt) {
    // A 1.5 m platform whose edge is at z = -3; the player walks off it towards +Z.
    Soup s;
    s.floor()
        .add(levelgen::make_box({-5.0f, 0.0f, -10.0f}, {5.0f, 1.5f, -3.0f}))
        .spawn({0.0f, 1.5f, -6.0f}, 180.0f);
    CollisionWorld world(s.level.vertices, s.level.indices);
    for (const bool run : {false, true}) {
        CharacterController c(world, ControllerSettings{}, s.level.spawn, 180.0f);
        ASSERT_TRUE(c.state().grounded);
        EXPECT_NEAR(c.state().feet.y, 1.5f, 0.02f);
        const Extremes r = walk(c, forward(run), 3.0f);
        EXPECT_GT(c.state().feet.z, -2.0f) << "off the edge";
        EXPECT_GT(r.min_y, -0.001f) << "never under the floor";
        EXPECT_NEAR(c.state().feet.y, 0.0f, 0.02f) << "landed on it";
        EXPECT_TRUE(c.state().grounded);
    }
}

TEST(Controller, JumpsAboutEightyCentimetresAndLands) {
    Soup s;
    s.floor().spawn({0, 0, 0});
    CollisionWorld world(s.level.vertices, s.level.indices);
    CharacterController c(world, ControllerSettings{}, s.level.spawn, 0.0f);
    MoveIntent jump;
    jump.jump = true;
    walk(c, {}, 0.2f);
    const Extremes r = walk(c, jump, 1.5f); // held: one jump, no bunny hops
    const ControllerSettings d;
    const float apex = d.jump_speed * d.jump_speed / (2.0f * d.gravity);
    EXPECT_NEAR(r.max_y, apex, 0.06f);
    EXPECT_TRUE(c.state().grounded);
    EXPECT_NEAR(c.state().feet.y, 0.0f, 0.02f);
}

TEST(Controller, TurnsAndClampsThePitch) {
    Soup s;
    s.floor().spawn({0, 0, 0});
    CollisionWorld world(s.level.vertices, s.level.indices);
    CharacterController c(world, ControllerSettings{}, s.level.spawn, 170.0f);
    c.look(20.0f, 120.0f);
    EXPECT_FLOAT_EQ(c.state().yaw_deg, -170.0f) << "wraps into (-180, 180]";
    EXPECT_FLOAT_EQ(c.state().pitch_deg, 89.0f);
    c.look(90.0f, -10.0f);
    EXPECT_FLOAT_EQ(c.state().yaw_deg, -80.0f);
    // Yaw 90 looks along -X (positive yaw turns left).
    CharacterController left(world, ControllerSettings{}, s.level.spawn, 90.0f);
    EXPECT_NEAR(left.forward().x, -1.0f, 1e-5f);
    walk(left, forward(), 1.0f);
    EXPECT_LT(left.state().feet.x, -3.0f);
}

TEST(Controller, AnEmptyWorldLetsThePlayerFall) {
    CollisionWorld world({}, {});
    EXPECT_EQ(world.triangle_count(), 0u);
    CharacterController c(world, ControllerSettings{}, glm::vec3(0.0f), 0.0f);
    walk(c, {}, 1.0f);
    EXPECT_LT(c.state().feet.y, -5.0f);
    EXPECT_FALSE(c.state().grounded);
}

} // namespace
