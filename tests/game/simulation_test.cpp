// The simulation of a run: script events against simulated time, the trace, and ten minutes of
// random input on the sample level without anything falling through the ground.
#include "simulation.hpp"
#include "test_levels.hpp"

#include <ink/assets/gltf_loader.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace {

using namespace ink;
using namespace ink::game;
namespace fs = std::filesystem;

constexpr double DT = 1.0 / 64.0;

std::vector<ScriptEvent> script(const std::string& text) {
    auto events = parse_input_script(text, "test");
    EXPECT_TRUE(events) << events.error().message;
    return events ? *events : std::vector<ScriptEvent>{};
}

int run(Simulation& sim) {
    int steps = 0;
    while (!sim.script_finished()) {
        (void)sim.apply_due_events();
        sim.step();
        ++steps;
    }
    return steps;
}

TEST(Simulation, EventsApplyAtTheStartOfTheFirstStepAtOrAfterTheirTime) {
    test::Soup s;
    s.floor().spawn({0.0f, 0.0f, 0.0f});
    Simulation sim(s.level, ControllerSettings{}, DT);
    sim.set_script(script("0 press W\n1 release W\n2 quit\n"));
    EXPECT_TRUE(sim.scripted());
    EXPECT_EQ(run(sim), 128) << "2 s of 1/64 s steps";
    EXPECT_DOUBLE_EQ(sim.time(), 2.0);
    // 64 steps with W down (t = 0 .. 63/64), accelerating to 4 m/s, then stopping.
    const float z = sim.player().state().feet.z;
    EXPECT_LT(z, -3.5f);
    EXPECT_GT(z, -4.3f);
    EXPECT_FALSE(sim.keys().is_down(ScriptKey::W));
}

TEST(Simulation, AScriptWithoutQuitEndsAfterItsLastEvent) {
    test::Soup s;
    s.floor().spawn({0.0f, 0.0f, 0.0f});
    Simulation sim(s.level, ControllerSettings{}, DT);
    sim.set_script(script("0 press D\n0.5 look 90 -10\n"));
    EXPECT_EQ(run(sim), 33) << "steps up to and including t = 0.5";
    EXPECT_FLOAT_EQ(sim.player().state().yaw_deg, 90.0f);
    EXPECT_FLOAT_EQ(sim.player().state().pitch_deg, -10.0f);
    EXPECT_GT(sim.player().state().feet.x, 0.5f) << "D strafes right (+X at yaw 0)";
}

TEST(Simulation, WindowEventsAreHandedToTheCaller) {
    test::Soup s;
    s.floor().spawn({0.0f, 0.0f, 0.0f});
    Simulation sim(s.level, ControllerSettings{}, DT);
    sim.set_script(script("0 resize 640 360\n0.01 minimize\n0.02 restore\n0.1 quit\n"));
    std::vector<ScriptAction> seen;
    while (!sim.script_finished()) {
        for (const ScriptEvent& e : sim.apply_due_events()) {
            seen.push_back(e.action);
        }
        sim.step();
    }
    const std::vector<ScriptAction> expected = {ScriptAction::Resize, ScriptAction::Minimize,
                                                ScriptAction::Restore};
    EXPECT_EQ(seen, expected);
}

TEST(Simulation, ViewKeyPressesAreHandedToTheCallerAndMoveNothing) {
    test::Soup s;
    s.floor().spawn({0.0f, 0.0f, 0.0f});
    Simulation sim(s.level, ControllerSettings{}, DT);
    sim.set_script(script("0 press 3\n0 release 3\n0.05 press O\n0.1 press 0\n0.2 quit\n"));
    std::vector<ScriptKey> seen;
    while (!sim.script_finished()) {
        for (const ScriptEvent& e : sim.apply_due_events()) {
            EXPECT_EQ(e.action, ScriptAction::Press) << "releases of view keys are dropped";
            seen.push_back(e.key);
        }
        sim.step();
    }
    EXPECT_EQ(seen, (std::vector<ScriptKey>{ScriptKey::Num3, ScriptKey::O, ScriptKey::Num0}));
    EXPECT_NEAR(sim.player().state().feet.x, 0.0f, 1e-4f);
    EXPECT_NEAR(sim.player().state().feet.z, 0.0f, 1e-4f);
}

TEST(Simulation, TheTraceHasAHeaderAndOneRowPerStep) {
    test::Soup s;
    s.floor().spawn({1.0f, 0.0f, 2.0f}, 30.0f);
    Simulation sim(s.level, ControllerSettings{}, DT);
    const fs::path path = fs::temp_directory_path() / "inkwell-sim-trace-test.csv";
    auto trace = TraceWriter::open(path);
    ASSERT_TRUE(trace) << trace.error().message;
    sim.set_trace(std::move(*trace));
    sim.set_script(script("0 press W\n0.25 quit\n"));
    EXPECT_EQ(run(sim), 16);
    ASSERT_TRUE(sim.finish());
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "t,x,y,z,yaw,pitch,grounded");
    int rows = 0;
    std::string last;
    while (std::getline(in, line)) {
        ++rows;
        last = line;
    }
    EXPECT_EQ(rows, 16);
    EXPECT_EQ(last, trace_row(0.25, sim.player().state()));
    EXPECT_EQ(last.rfind("0.250000,", 0), 0u) << last;
    EXPECT_NE(last.find(",30.0000,0.0000,1"), std::string::npos) << last;
    fs::remove(path);
    EXPECT_FALSE(TraceWriter::open("/nonexistent/dir/trace.csv"));
}

// Ten simulated minutes of random keys and looks on the sample level: the player stays above
// the ground, inside the courtyard's walls and out of every wall, at every step.
TEST(Simulation, TenMinutesOfRandomInputOnTheSampleLevelNeverFallThroughTheGround) {
    auto model = assets::load_gltf(fs::path(INK_SOURCE_DIR) / "assets/levels/courtyard.gltf");
    ASSERT_TRUE(model) << model.error().message;
    auto level = level_geometry(*model, "courtyard.gltf");
    ASSERT_TRUE(level) << level.error().message;

    std::mt19937 rng(20261216);
    std::uniform_real_distribution<double> gap(0.05, 1.5);
    std::uniform_int_distribution<int> key(0, static_cast<int>(MOVE_KEY_COUNT) - 1);
    std::uniform_real_distribution<double> turn(-120.0, 120.0);
    std::uniform_real_distribution<double> tilt(-30.0, 30.0);
    std::ostringstream text;
    for (double t = 0.0; t < 600.0; t += gap(rng)) {
        const int k = key(rng);
        const bool press = (rng() & 3u) != 0; // keys are down more often than up
        text << t << (press ? " press " : " release ") << script_key_name(static_cast<ScriptKey>(k))
             << "\n";
        if ((rng() & 1u) != 0) {
            text << t << " look " << turn(rng) << " " << tilt(rng) << "\n";
        }
    }
    text << "600 quit\n";

    Simulation sim(*level, ControllerSettings{}, DT);
    sim.set_script(script(text.str()));
    const Capsule& capsule = sim.player().settings().capsule;
    float min_y = 1e9f;
    float max_y = -1e9f;
    float max_depth = 0.0f;
    double travelled = 0.0;
    glm::vec3 last = sim.player().state().feet;
    int steps = 0;
    while (!sim.script_finished()) {
        (void)sim.apply_due_events();
        sim.step();
        ++steps;
        const glm::vec3 p = sim.player().state().feet;
        min_y = std::min(min_y, p.y);
        max_y = std::max(max_y, p.y);
        ASSERT_GT(p.y, -0.001f) << "under the ground at step " << steps;
        ASSERT_LT(std::abs(p.x), 17.4f - capsule.radius + 0.001f) << "through a wall at " << steps;
        ASSERT_LT(std::abs(p.z), 13.4f - capsule.radius + 0.001f) << "through a wall at " << steps;
        if (steps % 4 == 0) {
            for (const Contact& c : sim.world().contacts(capsule, p)) {
                max_depth = std::max(max_depth, c.depth);
            }
        }
        travelled += glm::length(p - last);
        last = p;
    }
    EXPECT_EQ(steps, 600 * 64);
    EXPECT_LT(max_depth, 0.02f) << "never deep inside geometry";
    EXPECT_GT(travelled, 600.0) << "the random walk went places";
    EXPECT_GT(max_y, 0.4f) << "it jumped or climbed at some point";
    EXPECT_GE(min_y, 0.0f);
}

} // namespace
