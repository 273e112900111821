#include "camera_path.hpp"

#include <ink/render/camera.hpp>

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ink::capture {

float orbit_phase(std::uint32_t seed) {
    // The golden angle spreads consecutive seeds evenly around the orbit. Computed in double
    // and reduced before narrowing so large seeds stay exact enough to be reproducible.
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    return static_cast<float>(
        std::fmod(static_cast<double>(seed) * golden, 2.0 * std::numbers::pi));
}

CameraPath make_orbit(const glm::vec3& eye, const glm::vec3& target, std::uint32_t period,
                      std::uint32_t seed) {
    CameraPath path;
    path.target = target;
    const glm::vec3 d = eye - target;
    path.radius = std::sqrt(d.x * d.x + d.z * d.z);
    path.height = d.y;
    if (path.radius < 1e-3f) {
        // A camera straight above (or below) the target: orbit at a small radius so look-at
        // keeps a defined up vector.
        path.radius = std::max(std::abs(d.y) * 0.05f, 1e-3f);
    }
    path.start_angle = std::atan2(d.z, d.x);
    path.phase = orbit_phase(seed);
    path.period = std::max<std::uint32_t>(period, 1);
    return path;
}

CameraPath make_walk(std::vector<scene::Transform> eyes, std::uint32_t period, std::uint32_t seed) {
    CameraPath path;
    path.period = std::max<std::uint32_t>(period, 1);
    path.phase = orbit_phase(seed);
    path.walk = std::move(eyes);
    const double turn = static_cast<double>(path.phase) / (2.0 * std::numbers::pi);
    path.walk_offset = static_cast<std::uint32_t>(turn * static_cast<double>(path.walk.size()));
    return path;
}

namespace {

// The walk step frame `frame` shows.
std::size_t walk_step(const CameraPath& path, std::uint32_t frame) {
    const std::uint64_t n = path.walk.size();
    const std::uint64_t along = std::uint64_t{frame % path.period} * n / path.period;
    return static_cast<std::size_t>((along + path.walk_offset) % n);
}

} // namespace

glm::vec3 eye_at(const CameraPath& path, std::uint32_t frame) {
    if (!path.walk.empty()) {
        return path.walk[walk_step(path, frame)].translation;
    }
    // Angle from the frame index modulo the period in double: the same view for the same index
    // on every segment, style and run.
    const double turn = static_cast<double>(frame % path.period) / static_cast<double>(path.period);
    const double angle = static_cast<double>(path.start_angle) + static_cast<double>(path.phase) +
                         2.0 * std::numbers::pi * turn;
    const auto a = static_cast<float>(angle);
    return path.target +
           glm::vec3(path.radius * std::cos(a), path.height, path.radius * std::sin(a));
}

scene::Transform camera_transform(const CameraPath& path, std::uint32_t frame) {
    if (!path.walk.empty()) {
        return path.walk[walk_step(path, frame)];
    }
    const glm::vec3 eye = eye_at(path, frame);
    const glm::mat4 world = render::look_at_world(eye, path.target);
    scene::Transform t;
    t.translation = eye;
    t.rotation = glm::quat_cast(glm::mat3(world));
    return t;
}

} // namespace ink::capture
