// The floor's `mesh` case (../shared/floor, README) drawn by Inkwell: 6 UV spheres of 128 x 66
// (99,840 triangles) in a 3 x 2 grid 2.2 apart, yfov 45 degrees, the grid filling 90% of the
// view, one directional light, through the App (ECS, style system, plan, record, present), each
// frame waited for like the floor's one fence per frame. scripts/bench-floor runs both and
// prints the ratio.
#include "bench_floor.hpp"

#include <ink/render/camera.hpp>
#include <ink/render/procedural.hpp>
#include <ink/styles/builtin.hpp>

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace ink::bench {

Result<std::unique_ptr<app::App>> make_floor_app(std::uint32_t width, std::uint32_t height,
                                                 const std::string& style,
                                                 const std::optional<scene::Outline>& outline) {
    app::AppOptions options;
    options.size = {width, height};
    options.pipeline_cache = "none";
    auto created = app::App::create(options);
    if (!created) {
        return created.error();
    }
    app::App& app = **created;
    app.add_plugin(styles::BuiltinStyles{});
    const auto id = app.styles().id_named(style);
    if (!id) {
        return error(ErrorKind::InvalidInput, "no style '" + style + "'");
    }
    auto mesh = app.renderer().add_mesh(render::make_sphere(1.0f, 128, 66));
    if (!mesh) {
        return mesh.error();
    }
    scene::MaterialData material;
    material.base_color = glm::vec4(0.9f, 0.6f, 0.3f, 1.0f);
    auto mat = app.renderer().add_material(material);
    if (!mat) {
        return mat.error();
    }
    ecs::World& world = app.world();
    constexpr int INSTANCES = 6;
    constexpr int COLS = 3;
    constexpr int ROWS = (INSTANCES + COLS - 1) / COLS;
    for (int i = 0; i < INSTANCES; ++i) {
        const glm::vec3 at((static_cast<float>(i % COLS) - 0.5f * (COLS - 1)) * 2.2f,
                           (static_cast<float>(i / COLS) - 0.5f * (ROWS - 1)) * 2.2f, 0.0f);
        const ecs::Entity e = world.create();
        world.emplace<scene::Transform>(e,
                                        scene::Transform{at, glm::quat(1, 0, 0, 0), glm::vec3(1)});
        world.emplace<scene::WorldTransform>(e);
        world.emplace<scene::Renderable>(e, scene::Renderable{*mesh, *mat, true});
        world.emplace<scene::Style>(e, scene::Style{*id});
        if (outline) {
            world.emplace<scene::Outline>(e, *outline);
        }
    }
    // The floor's camera: on +Z looking at the grid's centre, far enough for 90% of the view.
    const float fovy = glm::radians(45.0f);
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    const float grid_h = ROWS * 2.2f;
    const float grid_w = COLS * 2.2f;
    const float dist = std::max(grid_h / 0.9f / (2 * std::tan(fovy / 2)),
                                grid_w / 0.9f / (2 * std::tan(fovy / 2) * aspect)) +
                       1.0f;
    const ecs::Entity cam = world.create();
    world.emplace<scene::Transform>(
        cam, scene::Transform{glm::vec3(0, 0, dist), glm::quat(1, 0, 0, 0), glm::vec3(1)});
    world.emplace<scene::WorldTransform>(cam);
    scene::Camera camera;
    camera.yfov = fovy;
    camera.znear = 0.1f;
    camera.zfar = 100.0f;
    world.emplace<scene::Camera>(cam, camera);
    // The floor's light: one direction, Lambert with 0.15 ambient, no specular.
    const ecs::Entity sun = world.create();
    const glm::vec3 to_light = glm::normalize(glm::vec3(0.4f, 0.7f, 0.6f));
    world.emplace<scene::Transform>(
        sun, scene::Transform{glm::vec3(0),
                              glm::quat_cast(glm::mat3(render::look_at_world(
                                  glm::vec3(0), -to_light, glm::vec3(0, 1, 0)))),
                              glm::vec3(1)});
    world.emplace<scene::WorldTransform>(sun);
    scene::Light light;
    light.type = scene::LightType::Directional;
    light.diffuse = glm::vec3(0.85f);
    light.specular = glm::vec3(0.0f);
    light.ambient = glm::vec3(0.15f);
    world.emplace<scene::Light>(sun, light);
    if (auto prepared = app.prepare(); !prepared) {
        return prepared.error();
    }
    return created;
}

Result<void> floor_frame(app::App& app) {
    auto more = app.frame();
    if (!more) {
        return more.error();
    }
    app.device().wait_idle(); // the floor waits on its fence every frame
    return {};
}

} // namespace ink::bench
