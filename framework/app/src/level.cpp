#include <ink/app/app.hpp>
#include <ink/app/level.hpp>
#include <ink/core/log.hpp>
#include <ink/core/paths.hpp>
#include <ink/render/camera.hpp>
#include <ink/render/procedural.hpp>
#include <ink/render/style_system.hpp>
#include <ink/scene/components.hpp>
#include <ink/scene/style_names.hpp>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include <fstream>
#include <set>

namespace ink::app {
namespace {

using nlohmann::json;

// Parsing context: the file name for messages, warnings collected on the way.
struct Parser {
    std::string file;
    std::vector<std::string>* warnings;

    Error fail(const std::string& path, const std::string& what) const {
        return error(ErrorKind::InvalidInput, file + ": " + path + ": " + what);
    }
    void warn_unknown(const json& obj, const std::string& path,
                      std::initializer_list<const char*> known) const {
        for (auto it = obj.begin(); it != obj.end(); ++it) {
            bool found = false;
            for (const char* k : known) {
                found = found || it.key() == k;
            }
            if (!found) {
                warnings->push_back(file + ": " + path + "/" + it.key() + ": unknown key, ignored");
            }
        }
    }
    Result<glm::vec3> vec3(const json& v, const std::string& path) const {
        if (!v.is_array() || v.size() != 3) {
            return fail(path, "expected an array of 3 numbers");
        }
        glm::vec3 out(0.0f);
        for (int i = 0; i < 3; ++i) {
            if (!v[static_cast<std::size_t>(i)].is_number()) {
                return fail(path, "expected an array of 3 numbers");
            }
            out[i] = v[static_cast<std::size_t>(i)].get<float>();
            if (!std::isfinite(out[i])) {
                return fail(path, "not a finite number");
            }
        }
        return out;
    }
    Result<float> number(const json& v, const std::string& path, float lo, float hi) const {
        if (!v.is_number()) {
            return fail(path, "expected a number");
        }
        const float f = v.get<float>();
        if (!std::isfinite(f) || f < lo || f > hi) {
            return fail(path,
                        "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
        }
        return f;
    }
};

Result<scene::Style> parse_style(const Parser& p, const json& obj, const std::string& path) {
    scene::Style style;
    if (obj.contains("style")) {
        if (!obj["style"].is_string()) {
            return p.fail(path + "/style", "expected a style name");
        }
        auto model = scene::shading_model_named(obj["style"].get<std::string>());
        if (!model) {
            return p.fail(path + "/style",
                          "unknown style '" + obj["style"].get<std::string>() + "'");
        }
        style.model = *model;
    }
    if (obj.contains("shades")) {
        auto n = p.number(obj["shades"], path + "/shades", 1, 16);
        if (!n) {
            return n.error();
        }
        style.shades = static_cast<std::uint8_t>(*n);
    }
    if (obj.contains("bands")) {
        auto n = p.number(obj["bands"], path + "/bands", 1, scene::MAX_BANDS);
        if (!n) {
            return n.error();
        }
        style.bands = static_cast<std::uint8_t>(*n);
    }
    return style;
}

Result<scene::Light> parse_light(const Parser& p, const json& j, const std::string& path,
                                 glm::mat4& world) {
    if (!j.is_object()) {
        return p.fail(path, "expected an object");
    }
    p.warn_unknown(
        j, path, {"type", "position", "direction", "diffuse", "specular", "ambient", "k", "range"});
    scene::Light light;
    const std::string type = j.value("type", "point");
    if (type == "point") {
        light.type = scene::LightType::Point;
    } else if (type == "directional") {
        light.type = scene::LightType::Directional;
    } else {
        return p.fail(path + "/type", "unknown light type '" + type + "' (point|directional)");
    }
    world = glm::mat4(1.0f);
    if (j.contains("position")) {
        auto v = p.vec3(j["position"], path + "/position");
        if (!v) {
            return v.error();
        }
        world[3] = glm::vec4(*v, 1.0f);
    }
    if (j.contains("direction")) {
        auto v = p.vec3(j["direction"], path + "/direction");
        if (!v) {
            return v.error();
        }
        if (glm::length(*v) < 1e-6f) {
            return p.fail(path + "/direction", "must not be zero");
        }
        // Directional lights shine along their entity's -Z axis.
        world = render::look_at_world(glm::vec3(world[3]), glm::vec3(world[3]) + *v,
                                      std::abs(glm::normalize(*v).y) > 0.99f ? glm::vec3(1, 0, 0)
                                                                             : glm::vec3(0, 1, 0));
    }
    for (auto [key, target] : {std::pair{"diffuse", &light.diffuse},
                               {"specular", &light.specular},
                               {"ambient", &light.ambient}}) {
        if (j.contains(key)) {
            auto v = p.vec3(j[key], path + "/" + key);
            if (!v) {
                return v.error();
            }
            *target = *v;
        }
    }
    if (j.contains("k")) {
        auto k = p.number(j["k"], path + "/k", 0.0f, 1e12f);
        if (!k) {
            return k.error();
        }
        light.falloff_k = *k;
    }
    if (j.contains("range")) {
        auto r = p.number(j["range"], path + "/range", 0.0f, 1e9f);
        if (!r) {
            return r.error();
        }
        light.range = *r;
    }
    return light;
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
    Parser p{path.filename().string(), &info.warnings};
    json doc = json::parse(in, nullptr, false);
    if (doc.is_discarded()) {
        return p.fail("/", "not valid JSON");
    }
    if (!doc.is_object()) {
        return p.fail("/", "expected an object");
    }
    p.warn_unknown(doc, "", {"inkwell_level", "name", "camera", "lights", "objects"});
    if (doc.value("inkwell_level", 0) != 1) {
        return p.fail("/inkwell_level", "missing or unsupported version (expected 1)");
    }
    info.name = doc.value("name", path.stem().string());
    ecs::World& world = app.world();
    render::Renderer& renderer = app.renderer();

    if (!doc.contains("objects") || !doc["objects"].is_array()) {
        return p.fail("/objects", "expected an array of objects");
    }
    const json& objects = doc["objects"];
    for (std::size_t i = 0; i < objects.size(); ++i) {
        const std::string at = "/objects/" + std::to_string(i);
        const json& o = objects[i];
        if (!o.is_object()) {
            return p.fail(at, "expected an object");
        }
        p.warn_unknown(o, at,
                       {"name", "mesh", "detail", "position", "rotation_deg", "scale", "color",
                        "style", "shades", "bands", "outline"});
        if (!o.contains("mesh") || !o["mesh"].is_string()) {
            return p.fail(at + "/mesh", "expected a built-in mesh name");
        }
        float detail = 1.0f;
        if (o.contains("detail")) {
            auto d = p.number(o["detail"], at + "/detail", 0.1f, 16.0f);
            if (!d) {
                return d.error();
            }
            detail = *d;
        }
        const std::string mesh_name = o["mesh"].get<std::string>();
        auto mesh = render::make_named_mesh(mesh_name, detail);
        if (!mesh) {
            return p.fail(at + "/mesh", "unknown mesh '" + mesh_name +
                                            "' (sphere|torus|cube|plane|knot|cylinder)");
        }
        scene::Transform t;
        if (o.contains("position")) {
            auto v = p.vec3(o["position"], at + "/position");
            if (!v) {
                return v.error();
            }
            t.translation = *v;
        }
        if (o.contains("rotation_deg")) {
            auto v = p.vec3(o["rotation_deg"], at + "/rotation_deg");
            if (!v) {
                return v.error();
            }
            t.rotation = glm::quat(glm::radians(*v));
        }
        if (o.contains("scale")) {
            if (o["scale"].is_number()) {
                auto s = p.number(o["scale"], at + "/scale", -1e6f, 1e6f);
                if (!s) {
                    return s.error();
                }
                t.scale = glm::vec3(*s);
            } else {
                auto v = p.vec3(o["scale"], at + "/scale");
                if (!v) {
                    return v.error();
                }
                t.scale = *v;
            }
        }
        scene::MaterialData material;
        if (o.contains("color")) {
            auto v = p.vec3(o["color"], at + "/color");
            if (!v) {
                return v.error();
            }
            material.base_color = glm::vec4(glm::clamp(*v, 0.0f, 1.0f), 1.0f);
        }
        auto style = parse_style(p, o, at);
        if (!style) {
            return style.error();
        }
        auto mesh_handle = renderer.add_mesh(*mesh);
        if (!mesh_handle) {
            return mesh_handle.error();
        }
        auto material_handle = renderer.add_material(material);
        if (!material_handle) {
            return material_handle.error();
        }
        ecs::Entity e = world.create();
        world.emplace<scene::Name>(e, scene::Name{o.value("name", mesh_name)});
        world.emplace<scene::Transform>(e, t);
        world.emplace<scene::WorldTransform>(e);
        world.emplace<scene::Renderable>(e,
                                         scene::Renderable{*mesh_handle, *material_handle, true});
        world.emplace<scene::Style>(e, *style);
        info.entities.push_back(e);
        info.triangles += mesh->indices.size() / 3;
    }

    if (doc.contains("lights")) {
        if (!doc["lights"].is_array()) {
            return p.fail("/lights", "expected an array");
        }
        for (std::size_t i = 0; i < doc["lights"].size(); ++i) {
            glm::mat4 m(1.0f);
            auto light = parse_light(p, doc["lights"][i], "/lights/" + std::to_string(i), m);
            if (!light) {
                return light.error();
            }
            ecs::Entity e = world.create();
            scene::Transform t;
            t.translation = glm::vec3(m[3]);
            t.rotation = glm::quat_cast(glm::mat3(m));
            world.emplace<scene::Transform>(e, t);
            world.emplace<scene::WorldTransform>(e);
            world.emplace<scene::Light>(e, *light);
            info.entities.push_back(e);
        }
    }

    if (doc.contains("camera")) {
        const json& c = doc["camera"];
        if (!c.is_object()) {
            return p.fail("/camera", "expected an object");
        }
        p.warn_unknown(c, "/camera", {"position", "target", "yfov_deg", "near", "far"});
        if (!c.contains("position") || !c.contains("target")) {
            return p.fail("/camera", "needs position and target");
        }
        auto eye = p.vec3(c["position"], "/camera/position");
        if (!eye) {
            return eye.error();
        }
        auto target = p.vec3(c["target"], "/camera/target");
        if (!target) {
            return target.error();
        }
        if (glm::length(*target - *eye) < 1e-6f) {
            return p.fail("/camera", "position and target coincide");
        }
        scene::Camera camera;
        if (c.contains("yfov_deg")) {
            auto f = p.number(c["yfov_deg"], "/camera/yfov_deg", 1.0f, 170.0f);
            if (!f) {
                return f.error();
            }
            camera.yfov = glm::radians(*f);
        }
        if (c.contains("near")) {
            auto f = p.number(c["near"], "/camera/near", 1e-5f, 1e6f);
            if (!f) {
                return f.error();
            }
            camera.znear = *f;
        }
        if (c.contains("far")) {
            auto f = p.number(c["far"], "/camera/far", 0.0f, 1e9f);
            if (!f) {
                return f.error();
            }
            camera.zfar = *f;
        }
        const glm::mat4 m = render::look_at_world(*eye, *target);
        ecs::Entity e = world.create();
        scene::Transform t;
        t.translation = *eye;
        t.rotation = glm::quat_cast(glm::mat3(m));
        world.emplace<scene::Name>(e, scene::Name{"camera"});
        world.emplace<scene::Transform>(e, t);
        world.emplace<scene::WorldTransform>(e);
        world.emplace<scene::Camera>(e, camera);
        info.entities.push_back(e);
        info.has_camera = true;
        info.camera_target = *target;
    }
    for (const std::string& w : info.warnings) {
        log::warn("level", "{}", w);
    }
    return info;
}

} // namespace ink::app
