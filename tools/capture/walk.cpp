#include "walk.hpp"

#include <ink/timing/fixed_step.hpp>

#include <simulation.hpp>

namespace ink::capture {

std::filesystem::path walk_beside(const std::filesystem::path& level) {
    std::filesystem::path walk = level;
    walk.replace_extension(".walk");
    std::error_code ec;
    return std::filesystem::is_regular_file(walk, ec) ? walk : std::filesystem::path();
}

Result<std::vector<scene::Transform>> simulate_walk(const assets::Model& level,
                                                    const std::string& level_name,
                                                    const std::filesystem::path& script) {
    auto geometry = game::level_geometry(level, level_name);
    if (!geometry) {
        return geometry.error();
    }
    auto events = game::load_input_script(script);
    if (!events) {
        return events.error();
    }
    const timing::FixedStep fixed(timing::FixedStep::DEFAULT_HZ);
    game::Simulation sim(*geometry, game::ControllerSettings{}, fixed.step_seconds());
    sim.set_script(std::move(*events));
    std::vector<scene::Transform> eyes;
    // A walk without quit would end after its last event; cap it at an hour in any case.
    while (!sim.script_finished() && eyes.size() < 3600u * 64u) {
        (void)sim.apply_due_events();
        sim.step();
        scene::Transform t;
        t.translation = sim.player().eye();
        t.rotation = sim.player().view_rotation();
        eyes.push_back(t);
    }
    if (eyes.empty()) {
        return error(ErrorKind::InvalidInput,
                     script.string() + ": the walk ends before its first step");
    }
    return eyes;
}

} // namespace ink::capture
