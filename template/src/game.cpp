#include "game.hpp"

#include <ink/platform/input.hpp>
#include <ink/scene/components.hpp>
#include <ink/styles/cel_params.hpp>

#include <glm/gtc/quaternion.hpp>

#include <string_view>

namespace game {
namespace {

// The entity the scene file named `name` (glTF node names become scene::Name).
ink::ecs::Entity find_named(ink::ecs::World& world, std::string_view name) {
    ink::ecs::Entity found;
    world.view<const ink::scene::Name>().each([&](ink::ecs::Entity e, const ink::scene::Name& n) {
        if (n.value == name) {
            found = e;
        }
    });
    return found;
}

} // namespace

void spin_system(ink::ecs::World& world) {
    const auto dt = static_cast<float>(world.resource<ink::app::Time>().delta_seconds);
    world.view<ink::scene::Transform, const Spin>().each(
        [dt](ink::scene::Transform& t, const Spin& spin) {
            const glm::quat turn =
                glm::angleAxis(spin.radians_per_second * dt, glm::vec3(0.0f, 1.0f, 0.0f));
            t.rotation = glm::normalize(turn * t.rotation);
        });
}

void quit_on_escape(ink::ecs::World& world) {
    auto& input = world.resource<ink::platform::InputState>();
    if (input.was_pressed(ink::platform::Key::Escape)) {
        input.quit_requested = true;
    }
}

ink::Result<void> setup(ink::app::App& app) {
    ink::ecs::World& world = app.world();
    const ink::ecs::Entity crate = find_named(world, "crate");
    const ink::ecs::Entity ball = find_named(world, "ball");
    if (crate.is_null() || ball.is_null()) {
        return ink::error(ink::ErrorKind::InvalidInput,
                          "the scene has no node named \"crate\" or \"ball\"");
    }
    world.emplace_or_replace<Spin>(crate, Spin{0.8f});

    // A style picked in code: the file gives the crate and the ground theirs (node extras),
    // the ball gets cel-bands with three warm bands here. Any registered style name works.
    const auto bands = app.styles().id_named("cel-bands");
    if (!bands) {
        return ink::error(ink::ErrorKind::InvalidInput, "style cel-bands is not registered");
    }
    world.emplace_or_replace<ink::scene::Style>(ball, ink::scene::Style{*bands});
    ink::styles::CelParams params;
    params.bands = 3;
    params.thresholds = {0.3f, 0.7f, 1.0f, 1.0f};
    params.band_colors = {glm::vec3(0.45f, 0.4f, 0.6f), glm::vec3(0.8f, 0.78f, 0.85f),
                          glm::vec3(1.0f), glm::vec3(1.0f)};
    world.emplace_or_replace<ink::styles::CelParams>(ball, params);

    app.schedule().add_system(ink::ecs::Stage::Input, "quit_on_escape", quit_on_escape);
    app.schedule().add_system(ink::ecs::Stage::Update, "spin", spin_system);
    return {};
}

} // namespace game
