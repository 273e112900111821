#pragma once
// Projection helpers in Vulkan's conventions and a camera that frames given bounds.

#include <ink/render/draw_list.hpp>
#include <ink/scene/components.hpp>

#include <glm/glm.hpp>

namespace ink::render {

/// Right-handed perspective projection to Vulkan clip space (depth 0..1, y down).
/// zfar = 0 gives an infinite far plane.
glm::mat4 perspective(float yfov, float aspect, float znear, float zfar);
/// Right-handed orthographic projection to Vulkan clip space.
glm::mat4 orthographic(float xmag, float ymag, float znear, float zfar);

/// The view of a scene Camera whose entity has world matrix `world` (camera looks down -Z).
RenderView camera_view(const scene::Camera& camera, const glm::mat4& world, float target_aspect);

/// A perspective view from `direction` (pointing from the camera towards the bounds) that
/// frames the box [lo, hi] with some margin.
RenderView frame_bounds(const glm::vec3& lo, const glm::vec3& hi, float aspect,
                        const glm::vec3& direction = glm::vec3(-0.5f, -0.45f, -1.0f),
                        float yfov = 0.8f);

/// World matrix of a camera at `eye` looking at `target` (for scene::Camera entities).
glm::mat4 look_at_world(const glm::vec3& eye, const glm::vec3& target,
                        const glm::vec3& up = glm::vec3(0.0f, 1.0f, 0.0f));

} // namespace ink::render
