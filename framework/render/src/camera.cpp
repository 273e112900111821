#include <ink/render/camera.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace ink::render {

glm::mat4 perspective(float yfov, float aspect, float znear, float zfar) {
    const float f = 1.0f / std::tan(yfov * 0.5f);
    glm::mat4 p(0.0f);
    p[0][0] = f / aspect;
    p[1][1] = -f; // Vulkan clip space has y pointing down
    p[2][3] = -1.0f;
    if (zfar <= 0.0f) {
        p[2][2] = -1.0f;
        p[3][2] = -znear;
    } else {
        p[2][2] = zfar / (znear - zfar);
        p[3][2] = zfar * znear / (znear - zfar);
    }
    return p;
}

glm::mat4 orthographic(float xmag, float ymag, float znear, float zfar) {
    glm::mat4 p(1.0f);
    p[0][0] = 1.0f / xmag;
    p[1][1] = -1.0f / ymag;
    p[2][2] = 1.0f / (znear - zfar);
    p[3][2] = znear / (znear - zfar);
    return p;
}

RenderView camera_view(const scene::Camera& camera, const glm::mat4& world, float target_aspect) {
    RenderView v;
    v.view = glm::inverse(world);
    v.position = glm::vec3(world[3]);
    const float aspect = camera.aspect > 0.0f ? camera.aspect : target_aspect;
    if (camera.projection == scene::Projection::Orthographic) {
        v.proj = orthographic(camera.xmag, camera.ymag, camera.znear,
                              camera.zfar > 0.0f ? camera.zfar : 1000.0f);
    } else {
        v.proj = perspective(camera.yfov, aspect, camera.znear, camera.zfar);
    }
    return v;
}

glm::mat4 look_at_world(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up) {
    return glm::inverse(glm::lookAtRH(eye, target, up));
}

RenderView frame_bounds(const glm::vec3& lo, const glm::vec3& hi, float aspect,
                        const glm::vec3& direction, float yfov) {
    const glm::vec3 centre = (lo + hi) * 0.5f;
    const float radius = std::max(glm::length(hi - lo) * 0.5f, 1e-3f);
    // Distance at which a sphere of this radius fits the narrower field of view.
    const float half = std::min(yfov * 0.5f, std::atan(std::tan(yfov * 0.5f) * aspect));
    const float distance = radius / std::sin(half) * 1.05f;
    const glm::vec3 dir = glm::normalize(direction);
    const glm::vec3 eye = centre - dir * distance;
    RenderView v;
    v.view = glm::lookAtRH(eye, centre, glm::vec3(0.0f, 1.0f, 0.0f));
    v.position = eye;
    v.proj = perspective(yfov, aspect, std::max(distance - radius * 1.5f, distance * 0.01f),
                         distance + radius * 1.5f);
    return v;
}

} // namespace ink::render
