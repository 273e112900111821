#include "builders.hpp"
#include "inkwell_extras.hpp"
#include "validate.hpp"

#include <ink/scene/hierarchy.hpp>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <deque>
#include <string>

namespace ink::assets::detail {
namespace {

// A glTF matrix as TRS (scene::decompose puts a reflection in scale.x). Shear and projection
// cannot be represented: warned.
bool finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            if (!std::isfinite(m[c][r])) {
                return false;
            }
        }
    }
    return true;
}

scene::Transform decompose_matrix(const std::vector<double>& m, const std::string& path,
                                  const std::string& name, Diagnostics& diag) {
    float values[16];
    for (int i = 0; i < 16; ++i) {
        values[i] = static_cast<float>(m[static_cast<std::size_t>(i)]);
    }
    const glm::mat4 matrix = glm::make_mat4(values); // glTF is column-major, as glm
    const scene::Transform t = scene::decompose(matrix);
    if (!finite(scene::local_matrix(t))) {
        // Finite numbers whose squares overflow (the scale is a vector length): not drawable.
        diag.error(path + "/matrix", "node \"" + name +
                                         "\" decomposes to NaN or infinity "
                                         "(values too large for 32-bit floats)");
        return t;
    }
    const glm::mat4 back = scene::local_matrix(t);
    float error = 0.0f;
    float size = 1.0f;
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            error = std::max(error, std::abs(back[c][r] - matrix[c][r]));
            size = std::max(size, std::abs(matrix[c][r]));
        }
    }
    if (!(error <= 1e-3f * size)) {
        diag.warn(path + "/matrix", "has shear or projection; approximated by translation, "
                                    "rotation and scale");
    }
    return t;
}

scene::Transform node_transform(const tinygltf::Node& node, const std::string& path,
                                const std::string& name, Diagnostics& diag) {
    if (node.matrix.size() == 16) {
        return decompose_matrix(node.matrix, path, name, diag);
    }
    scene::Transform t;
    if (node.translation.size() == 3) {
        t.translation = glm::vec3(node.translation[0], node.translation[1], node.translation[2]);
    }
    if (node.rotation.size() == 4) {
        // glTF stores x, y, z, w; glm::quat's constructor takes w first.
        t.rotation = glm::normalize(
            glm::quat(static_cast<float>(node.rotation[3]), static_cast<float>(node.rotation[0]),
                      static_cast<float>(node.rotation[1]), static_cast<float>(node.rotation[2])));
    }
    if (node.scale.size() == 3) {
        t.scale = glm::vec3(node.scale[0], node.scale[1], node.scale[2]);
    }
    return t;
}

scene::Camera camera_of(const tinygltf::Camera& c) {
    scene::Camera out;
    if (c.type == "orthographic") {
        out.projection = scene::Projection::Orthographic;
        out.xmag = static_cast<float>(std::abs(c.orthographic.xmag));
        out.ymag = static_cast<float>(std::abs(c.orthographic.ymag));
        out.znear = static_cast<float>(c.orthographic.znear);
        out.zfar = static_cast<float>(c.orthographic.zfar);
    } else {
        out.yfov = static_cast<float>(c.perspective.yfov);
        out.znear = static_cast<float>(c.perspective.znear);
        out.zfar = static_cast<float>(c.perspective.zfar); // 0: infinite, as in glTF
    }
    return out; // aspect stays 0: the render target's aspect, so nothing is stretched
}

// KHR_lights_punctual onto the paper's light: colour as diffuse and specular; point and spot
// intensity (candela) as the fall-off constant k of min(k / r^2, 1); directional lux scales
// the colour.
scene::Light light_from(const tinygltf::Light& l) {
    scene::Light out;
    const glm::vec3 color =
        l.color.size() == 3 ? glm::vec3(l.color[0], l.color[1], l.color[2]) : glm::vec3(1.0f);
    out.diffuse = out.specular = color;
    out.range = static_cast<float>(l.range);
    if (l.type == "directional") {
        out.type = scene::LightType::Directional;
        out.diffuse = out.specular = color * static_cast<float>(l.intensity);
    } else {
        out.type = l.type == "spot" ? scene::LightType::Spot : scene::LightType::Point;
        out.falloff_k = static_cast<float>(l.intensity);
        out.inner_cone = static_cast<float>(l.spot.innerConeAngle);
        out.outer_cone = static_cast<float>(l.spot.outerConeAngle);
    }
    return out;
}

void grow_bounds(const scene::MeshData& mesh, const glm::mat4& world, bool& any, glm::vec3& lo,
                 glm::vec3& hi) {
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 local((corner & 1) ? mesh.bounds_max.x : mesh.bounds_min.x,
                              (corner & 2) ? mesh.bounds_max.y : mesh.bounds_min.y,
                              (corner & 4) ? mesh.bounds_max.z : mesh.bounds_min.z);
        const glm::vec3 p = glm::vec3(world * glm::vec4(local, 1.0f));
        lo = any ? glm::min(lo, p) : p;
        hi = any ? glm::max(hi, p) : p;
        any = true;
    }
}

} // namespace

void build_nodes(const tinygltf::Model& model, BuiltMeshes built, Diagnostics& diag, Model& out) {
    out.meshes = std::move(built.meshes);
    for (const tinygltf::Camera& c : model.cameras) {
        out.cameras.push_back(camera_of(c));
    }
    std::vector<std::int32_t> light_index(model.lights.size(), -1);
    for (std::size_t i = 0; i < model.lights.size(); ++i) {
        const std::string& type = model.lights[i].type;
        if (type == "directional" || type == "point" || type == "spot") {
            light_index[i] = static_cast<std::int32_t>(out.lights.size());
            out.lights.push_back(light_from(model.lights[i]));
        }
    }

    out.nodes.resize(model.nodes.size());
    bool skin_warned = false;
    for (std::size_t i = 0; i < model.nodes.size(); ++i) {
        const tinygltf::Node& src = model.nodes[i];
        Node& node = out.nodes[i];
        const std::string path = json_path("nodes", i);
        node.name = src.name.empty() ? "node " + std::to_string(i) : src.name;
        node.transform = node_transform(src, path, node.name, diag);
        node.camera = src.camera;
        node.extras = to_json(src.extras);
        if (const int light = node_light(src); light >= 0) {
            node.light = light_index[static_cast<std::size_t>(light)];
        }
        if (src.mesh >= 0) {
            node.meshes = built.of_gltf_mesh[static_cast<std::size_t>(src.mesh)];
        }
        for (int child : src.children) {
            node.children.push_back(static_cast<std::uint32_t>(child));
            out.nodes[static_cast<std::size_t>(child)].parent = static_cast<std::int32_t>(i);
        }
        if (src.skin >= 0 && !skin_warned) {
            diag.warn(path + "/skin", "skins are ignored; meshes are drawn in their bind pose");
            skin_warned = true;
        }
    }
    if (!model.animations.empty()) {
        diag.warn("/animations", "animations are ignored");
    }

    if (diag.failed()) {
        return;
    }
    // Parents before children (validate_nodes proved the graph is a forest): world matrices,
    // inherited styles. A mirroring (negative-determinant) node draws its meshes as they are: the
    // renderer flips the front face for it from the live world matrix (KEY_FRONT_CLOCKWISE).
    std::deque<std::uint32_t> queue;
    for (std::size_t i = 0; i < out.nodes.size(); ++i) {
        if (out.nodes[i].parent < 0) {
            queue.push_back(static_cast<std::uint32_t>(i));
        }
    }
    while (!queue.empty()) {
        const std::uint32_t i = queue.front();
        queue.pop_front();
        Node& node = out.nodes[i];
        if (node.parent >= 0) {
            const Node& parent = out.nodes[static_cast<std::size_t>(node.parent)];
            node.world = parent.world * scene::local_matrix(node.transform);
            node.inkwell = parent.inkwell;
            node.inkwell_origins = parent.inkwell_origins;
        } else {
            node.world = scene::local_matrix(node.transform);
        }
        if (!finite(node.world)) {
            diag.error(json_path("nodes", i), "node \"" + node.name +
                                                  "\": its world transform (the parent chain "
                                                  "applied) holds NaN or infinity");
            return;
        }
        merge_inkwell_extras(model.nodes[i].extras, json_path("nodes", i) + "/extras", node, diag);
        for (std::uint32_t child : node.children) {
            queue.push_back(child);
        }
    }

    const bool default_valid = valid_index(model.defaultScene, model.scenes.size());
    for (const tinygltf::Scene& s : model.scenes) {
        SceneNodes scene{s.name, {}};
        for (int root : s.nodes) {
            scene.roots.push_back(static_cast<std::uint32_t>(root));
        }
        out.scenes.push_back(std::move(scene));
    }
    if (out.scenes.empty() || (model.defaultScene >= 0 && !default_valid)) {
        SceneNodes all{"all root nodes", {}};
        for (std::size_t i = 0; i < out.nodes.size(); ++i) {
            if (out.nodes[i].parent < 0) {
                all.roots.push_back(static_cast<std::uint32_t>(i));
            }
        }
        if (out.scenes.empty() && !all.roots.empty()) {
            diag.warn("/scenes", "no scene; showing every root node");
        }
        out.scenes.push_back(std::move(all));
        out.default_scene = static_cast<std::uint32_t>(out.scenes.size() - 1);
    } else {
        out.default_scene = default_valid ? static_cast<std::uint32_t>(model.defaultScene) : 0;
    }

    bool any = false;
    std::vector<std::uint32_t> stack(out.scenes[out.default_scene].roots.rbegin(),
                                     out.scenes[out.default_scene].roots.rend());
    while (!stack.empty()) {
        const Node& node = out.nodes[stack.back()];
        stack.pop_back();
        for (std::uint32_t mesh : node.meshes) {
            grow_bounds(out.meshes[mesh], node.world, any, out.bounds_min, out.bounds_max);
            out.triangle_count += out.meshes[mesh].indices.size() / 3;
        }
        stack.insert(stack.end(), node.children.rbegin(), node.children.rend());
    }
    for (int axis = 0; axis < 3; ++axis) {
        if (!std::isfinite(out.bounds_min[axis]) || !std::isfinite(out.bounds_max[axis])) {
            diag.error("/nodes", "transforms take the scene's bounds to infinity");
            return;
        }
    }
    if (out.triangle_count == 0) {
        diag.warn("", "the default scene draws nothing");
    }
}

} // namespace ink::assets::detail
