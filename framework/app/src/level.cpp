#include <ink/app/app.hpp>
#include <ink/app/level.hpp>
#include <ink/core/json_reader.hpp>
#include <ink/core/log.hpp>
#include <ink/core/paths.hpp>
#include <ink/render/camera.hpp>
#include <ink/render/object_look.hpp>
#include <ink/render/procedural.hpp>
#include <ink/scene/components.hpp>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include <array>
#include <fstream>

namespace ink::app {
namespace {

using nlohmann::json;

// Any finite value a transform or colour may reasonably hold.
constexpr Range ANY{-1e9, 1e9};

// Reads "position"/"direction" etc. as a vec3 when present.
Result<bool> read_vec3(JsonReader& in, std::string_view key, glm::vec3& out,
                       const Range& range = ANY) {
    return in.read(key, out, range);
}

Result<scene::Light> parse_light(JsonReader& in, glm::mat4& world) {
    INK_TRY(in.expect_object());
    scene::Light light;
    std::string type = "point";
    INK_TRY(in.read("type", type));
    if (type == "point") {
        light.type = scene::LightType::Point;
    } else if (type == "directional") {
        light.type = scene::LightType::Directional;
    } else {
        return in.fail("type", "unknown light type '" + type + "' (point|directional)");
    }
    world = glm::mat4(1.0f);
    glm::vec3 position(0.0f);
    auto has_position = read_vec3(in, "position", position);
    if (!has_position) {
        return has_position.error();
    }
    world[3] = glm::vec4(position, 1.0f);
    glm::vec3 direction(0.0f);
    auto has_direction = read_vec3(in, "direction", direction);
    if (!has_direction) {
        return has_direction.error();
    }
    if (*has_direction) {
        if (glm::length(direction) < 1e-6f) {
            return in.fail("direction", "must not be zero");
        }
        // Directional lights shine along their entity's -Z axis.
        world = render::look_at_world(position, position + direction,
                                      std::abs(glm::normalize(direction).y) > 0.99f
                                          ? glm::vec3(1, 0, 0)
                                          : glm::vec3(0, 1, 0));
    }
    INK_TRY(read_vec3(in, "diffuse", light.diffuse, Range{0.0, 1e6}));
    INK_TRY(read_vec3(in, "specular", light.specular, Range{0.0, 1e6}));
    INK_TRY(read_vec3(in, "ambient", light.ambient, Range{0.0, 1e6}));
    INK_TRY(in.read("k", light.falloff_k, Range{0.0, 1e12}));
    INK_TRY(in.read("range", light.range, Range{0.0, 1e9}));
    in.warn_unread();
    return light;
}

Result<void> load_object(App& app, JsonReader& in, LevelInfo& info) {
    INK_TRY(in.expect_object());
    std::string mesh_name;
    auto has_mesh = in.read("mesh", mesh_name);
    if (!has_mesh) {
        return has_mesh.error();
    }
    if (!*has_mesh) {
        return in.fail("mesh", "missing (a built-in mesh name)");
    }
    float detail = 1.0f;
    INK_TRY(in.read("detail", detail, Range{0.1, 16.0}));
    auto mesh = render::make_named_mesh(mesh_name, detail);
    if (!mesh) {
        return in.fail("mesh",
                       "unknown mesh '" + mesh_name + "' (sphere|torus|cube|plane|knot|cylinder)");
    }
    scene::Transform t;
    INK_TRY(read_vec3(in, "position", t.translation));
    glm::vec3 rotation(0.0f);
    auto rotated = read_vec3(in, "rotation_deg", rotation);
    if (!rotated) {
        return rotated.error();
    }
    t.rotation = glm::quat(glm::radians(rotation));
    if (const json* scale = in.find("scale"); scale != nullptr && scale->is_number()) {
        float uniform = 1.0f;
        INK_TRY(in.read("scale", uniform, Range{-1e6, 1e6}));
        t.scale = glm::vec3(uniform);
    } else {
        INK_TRY(read_vec3(in, "scale", t.scale, Range{-1e6, 1e6}));
    }
    scene::MaterialData material;
    glm::vec3 color(1.0f);
    auto coloured = read_vec3(in, "color", color, Range{0.0, 1.0});
    if (!coloured) {
        return coloured.error();
    }
    material.base_color = glm::vec4(color, 1.0f);
    std::string name = mesh_name;
    INK_TRY(in.read("name", name));
    auto look = render::parse_look(app.styles(), in, true);
    if (!look) {
        return look.error();
    }
    in.warn_unread();

    auto mesh_handle = app.renderer().add_mesh(*mesh);
    if (!mesh_handle) {
        return mesh_handle.error();
    }
    auto material_handle = app.renderer().add_material(material);
    if (!material_handle) {
        return material_handle.error();
    }
    ecs::World& world = app.world();
    ecs::Entity e = world.create();
    world.emplace<scene::Name>(e, scene::Name{name});
    world.emplace<scene::Transform>(e, t);
    world.emplace<scene::WorldTransform>(e);
    world.emplace<scene::Renderable>(e, scene::Renderable{*mesh_handle, *material_handle, true});
    render::apply_look(*look, world, e);
    info.entities.push_back(e);
    info.triangles += mesh->indices.size() / 3;
    return {};
}

Result<void> load_camera(App& app, JsonReader& in, LevelInfo& info) {
    INK_TRY(in.expect_object());
    glm::vec3 eye(0.0f);
    glm::vec3 target(0.0f);
    auto has_eye = read_vec3(in, "position", eye);
    if (!has_eye) {
        return has_eye.error();
    }
    auto has_target = read_vec3(in, "target", target);
    if (!has_target) {
        return has_target.error();
    }
    if (!*has_eye || !*has_target) {
        return in.fail_here("needs position and target");
    }
    if (glm::length(target - eye) < 1e-6f) {
        return in.fail_here("position and target coincide");
    }
    scene::Camera camera;
    float yfov_deg = glm::degrees(camera.yfov);
    INK_TRY(in.read("yfov_deg", yfov_deg, Range{1.0, 170.0}));
    camera.yfov = glm::radians(yfov_deg);
    INK_TRY(in.read("near", camera.znear, Range{1e-5, 1e6}));
    INK_TRY(in.read("far", camera.zfar, Range{0.0, 1e9}));
    in.warn_unread();
    const glm::mat4 m = render::look_at_world(eye, target);
    ecs::World& world = app.world();
    ecs::Entity e = world.create();
    scene::Transform t;
    t.translation = eye;
    t.rotation = glm::quat_cast(glm::mat3(m));
    world.emplace<scene::Name>(e, scene::Name{"camera"});
    world.emplace<scene::Transform>(e, t);
    world.emplace<scene::WorldTransform>(e);
    world.emplace<scene::Camera>(e, camera);
    info.entities.push_back(e);
    info.has_camera = true;
    info.camera_target = target;
    return {};
}

Result<void> load_document(App& app, JsonReader& root, LevelInfo& info) {
    INK_TRY(root.expect_object());
    int version = 0;
    INK_TRY(root.read("inkwell_level", version, 0, 1000000));
    if (version != 1) {
        return root.fail("inkwell_level", "missing or unsupported version (expected 1)");
    }
    INK_TRY(root.read("name", info.name));
    auto objects = root.array("objects", 0, 1000000);
    if (!objects) {
        return objects.error();
    }
    if (!*objects) {
        return root.fail("objects", "expected an array of objects");
    }
    for (std::size_t i = 0; i < **objects; ++i) {
        JsonReader object = root.element("objects", i);
        INK_TRY(load_object(app, object, info));
    }
    auto lights = root.array("lights", 0, 1000000);
    if (!lights) {
        return lights.error();
    }
    for (std::size_t i = 0; *lights && i < **lights; ++i) {
        JsonReader in = root.element("lights", i);
        glm::mat4 m(1.0f);
        auto light = parse_light(in, m);
        if (!light) {
            return light.error();
        }
        ecs::World& world = app.world();
        ecs::Entity e = world.create();
        scene::Transform t;
        t.translation = glm::vec3(m[3]);
        t.rotation = glm::quat_cast(glm::mat3(m));
        world.emplace<scene::Transform>(e, t);
        world.emplace<scene::WorldTransform>(e);
        world.emplace<scene::Light>(e, *light);
        info.entities.push_back(e);
    }
    auto camera = root.object("camera");
    if (!camera) {
        return camera.error();
    }
    if (*camera) {
        INK_TRY(load_camera(app, **camera, info));
    }
    root.warn_unread();
    return {};
}

} // namespace

std::filesystem::path default_level_path() {
    return asset_dir() / "levels" / "demo.json";
}

Result<LevelInfo> load_level(App& app, const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) {
        return error(ErrorKind::NotFound, path.string() + ": cannot open level file");
    }
    LevelInfo info;
    info.name = path.stem().string();
    const std::string file = path.filename().string();
    json doc = json::parse(in, nullptr, false);
    if (doc.is_discarded()) {
        return error(ErrorKind::InvalidInput, file + ": /: not valid JSON");
    }
    JsonReader root(doc, file, "", &info.warnings);
    INK_TRY(load_document(app, root, info));
    for (const std::string& w : info.warnings) {
        log::warn("level", "{}", w);
    }
    return info;
}

} // namespace ink::app
