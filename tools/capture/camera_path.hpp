#pragma once
// The capture's camera: an orbit about the vertical axis through the level camera's target, at
// the level camera's distance and height, one turn per `period` frames. Frame i of every style
// sees the same view; the seed only shifts where on the orbit frame 0 lies.

#include "capture_types.hpp"

#include <ink/scene/components.hpp>

#include <cstdint>

namespace ink::capture {

/// Orbit phase of a seed: seed x the golden angle, modulo one turn (seed 0 gives 0, so frame 0
/// is the level's own view).
float orbit_phase(std::uint32_t seed);

/// An orbit through `eye` around `target`, one turn per `period` (>= 1) frames.
CameraPath make_orbit(const glm::vec3& eye, const glm::vec3& target, std::uint32_t period,
                      std::uint32_t seed);

/// Where the eye is on frame `frame` of the path.
glm::vec3 eye_at(const CameraPath& path, std::uint32_t frame);

/// The camera entity's Transform on frame `frame` (looking at the target).
scene::Transform camera_transform(const CameraPath& path, std::uint32_t frame);

} // namespace ink::capture
