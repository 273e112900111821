// The game's systems without a window or a GPU: a World, the components, one call. Exits 1 with
// a message when a check fails (ctest shows it).
#include "game.hpp"

#include <ink/scene/components.hpp>

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <cstdio>

namespace {

int failures = 0;

void check(bool ok, const char* what) {
    if (!ok) {
        std::fprintf(stderr, "FAILED: %s\n", what);
        ++failures;
    }
}

} // namespace

int main() {
    ink::ecs::World world;
    world.set_resource<ink::app::Time>().delta_seconds = 0.25;
    const ink::ecs::Entity spinning = world.create();
    world.emplace<ink::scene::Transform>(spinning);
    world.emplace<game::Spin>(spinning, game::Spin{2.0f});
    const ink::ecs::Entity still = world.create();
    world.emplace<ink::scene::Transform>(still);

    game::spin_system(world);
    game::spin_system(world);

    // Two frames of 0.25 s at 2 rad/s: a turn of 1 rad about +Y.
    const glm::quat r = world.get<ink::scene::Transform>(spinning).rotation;
    check(std::abs(glm::angle(r) - 1.0f) < 1e-5f, "the spinning entity turned by 1 rad");
    check(std::abs(glm::axis(r).y - 1.0f) < 1e-5f, "about the up axis");
    check(world.get<ink::scene::Transform>(spinning).translation == glm::vec3(0.0f),
          "without moving");
    check(world.get<ink::scene::Transform>(still).rotation == glm::quat(1.0f, 0.0f, 0.0f, 0.0f),
          "an entity without Spin stays as it was");

    auto& input = world.set_resource<ink::platform::InputState>();
    game::quit_on_escape(world);
    check(!input.quit_requested, "no quit without Escape");
    input.pressed[static_cast<std::size_t>(ink::platform::Key::Escape)] = true;
    game::quit_on_escape(world);
    check(input.quit_requested, "Escape quits");

    if (failures == 0) {
        std::printf("game tests passed\n");
    }
    return failures == 0 ? 0 : 1;
}
