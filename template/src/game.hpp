#pragma once
// The game's own part: a component, the systems that give it meaning, and the styles chosen in
// code. Everything else (windows, GPU, drawing, the scene file) is Inkwell's.

#include <ink/app/app.hpp>
#include <ink/ecs/world.hpp>

namespace game {

/// A component of the game's own: any plain struct is one. Turns its entity about the up axis.
struct Spin {
    float radians_per_second = 1.0f;
};

/// Update stage: turns every entity with Spin and a Transform by its rate times the frame time.
void spin_system(ink::ecs::World& world);

/// Input stage: Escape ends the game.
void quit_on_escape(ink::ecs::World& world);

/// Hooks the game into a loaded scene: Spin on the crate, the ball's style, the systems.
ink::Result<void> setup(ink::app::App& app);

} // namespace game
