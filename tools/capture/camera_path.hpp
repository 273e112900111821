#pragma once
// The capture's camera: a scripted walk through the level (the game's controller playing a walk
// script, sampled evenly over `period` frames), or an orbit about the vertical axis through the
// level camera's target, at its distance and height, one turn per `period` frames. Frame i of
// every style sees the same view; the seed only shifts where on the path frame 0 lies.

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

/// A walk through `eyes` (the eye after each step of a walk script), sampled evenly over
/// `period` (>= 1) frames; the seed moves frame 0 along it (seed 0: the walk's start).
CameraPath make_walk(std::vector<scene::Transform> eyes, std::uint32_t period, std::uint32_t seed);

/// Where the eye is on frame `frame` of the path.
glm::vec3 eye_at(const CameraPath& path, std::uint32_t frame);

/// The camera entity's Transform on frame `frame` (looking at the target).
scene::Transform camera_transform(const CameraPath& path, std::uint32_t frame);

} // namespace ink::capture
