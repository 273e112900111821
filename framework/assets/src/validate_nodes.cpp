#include "validate.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

namespace ink::assets::detail {
namespace {

void validate_transform(const tinygltf::Node& node, const std::string& path, Diagnostics& diag) {
    struct Field {
        const char* name;
        const std::vector<double>& values;
        std::size_t size;
    };
    const Field fields[] = {{"matrix", node.matrix, 16},
                            {"translation", node.translation, 3},
                            {"rotation", node.rotation, 4},
                            {"scale", node.scale, 3}};
    for (const Field& f : fields) {
        if (f.values.empty()) {
            continue;
        }
        if (f.values.size() != f.size) {
            diag.error(path + "/" + f.name, "must have " + std::to_string(f.size) + " numbers");
        } else if (!all_finite(f.values)) {
            diag.error(path + "/" + f.name, "holds NaN, infinity or a value beyond float range");
        }
    }
    if (node.rotation.size() == 4 && all_finite(node.rotation)) {
        const double len2 =
            node.rotation[0] * node.rotation[0] + node.rotation[1] * node.rotation[1] +
            node.rotation[2] * node.rotation[2] + node.rotation[3] * node.rotation[3];
        if (len2 < 1e-12) {
            diag.error(path + "/rotation", "zero quaternion");
        }
    }
    if (!node.matrix.empty() &&
        (!node.translation.empty() || !node.rotation.empty() || !node.scale.empty())) {
        diag.warn(path, "has both matrix and TRS; the matrix wins");
    }
}

// One parent per node, no cycles, depth within the limit. Walks parent links iteratively.
void validate_hierarchy(const tinygltf::Model& model, const LoadOptions& options,
                        Diagnostics& diag) {
    const std::size_t n = model.nodes.size();
    std::vector<int> parent(n, -1);
    for (std::size_t i = 0; i < n; ++i) {
        const auto& children = model.nodes[i].children;
        for (std::size_t c = 0; c < children.size(); ++c) {
            const int child = children[c];
            const std::string path = json_path("nodes", i) + "/children/" + std::to_string(c);
            if (!valid_index(child, n)) {
                diag.error(path, "node " + std::to_string(child) + " does not exist");
            } else if (static_cast<std::size_t>(child) == i) {
                diag.error(path, "node is its own child (NODE_LOOP)");
            } else if (parent[static_cast<std::size_t>(child)] != -1) {
                diag.error(path, "node " + std::to_string(child) + " already has parent " +
                                     std::to_string(parent[static_cast<std::size_t>(child)]));
            } else {
                parent[static_cast<std::size_t>(child)] = static_cast<int>(i);
            }
        }
    }
    if (diag.failed()) {
        return;
    }
    // depth[i]: -1 unknown, -2 on the current walk; a walk reaching a -2 node found a loop.
    std::vector<int> depth(n, -1);
    std::vector<std::size_t> walk;
    for (std::size_t start = 0; start < n; ++start) {
        walk.clear();
        std::size_t cur = start;
        while (depth[cur] == -1) {
            depth[cur] = -2;
            walk.push_back(cur);
            if (parent[cur] < 0) {
                break;
            }
            cur = static_cast<std::size_t>(parent[cur]);
        }
        if (depth[cur] == -2 && parent[cur] >= 0) {
            diag.error(json_path("nodes", cur), "is part of a cycle (NODE_LOOP)");
            return;
        }
        int d = depth[cur] >= 0 ? depth[cur] : 0;
        for (auto it = walk.rbegin(); it != walk.rend(); ++it) {
            if (*it == cur && depth[cur] == -2) {
                depth[cur] = 0; // the root of this walk
                continue;
            }
            depth[*it] = ++d;
        }
        if (d > options.max_node_depth) {
            diag.error(json_path("nodes", start),
                       "hierarchy deeper than " + std::to_string(options.max_node_depth));
            return;
        }
    }
    for (std::size_t s = 0; s < model.scenes.size(); ++s) {
        const auto& roots = model.scenes[s].nodes;
        for (std::size_t r = 0; r < roots.size(); ++r) {
            const std::string path = json_path("scenes", s) + "/nodes/" + std::to_string(r);
            if (!valid_index(roots[r], n)) {
                diag.error(path, "node " + std::to_string(roots[r]) + " does not exist");
            } else if (parent[static_cast<std::size_t>(roots[r])] != -1) {
                diag.error(path,
                           "node " + std::to_string(roots[r]) + " is not a root (it has a parent)");
            }
        }
    }
}

void validate_cameras(const tinygltf::Model& model, Diagnostics& diag) {
    for (std::size_t i = 0; i < model.cameras.size(); ++i) {
        const tinygltf::Camera& cam = model.cameras[i];
        const std::string path = json_path("cameras", i);
        if (cam.type == "perspective") {
            const auto& p = cam.perspective;
            const bool ok = finite_float(p.yfov) && p.yfov > 0.0 && finite_float(p.znear) &&
                            p.znear > 0.0 && finite_float(p.zfar) &&
                            (p.zfar == 0.0 || p.zfar > p.znear) && finite_float(p.aspectRatio) &&
                            p.aspectRatio >= 0.0;
            if (!ok) {
                diag.error(path + "/perspective",
                           "needs yfov > 0, znear > 0, zfar > znear (or none), aspectRatio >= 0");
            }
        } else if (cam.type == "orthographic") {
            const auto& o = cam.orthographic;
            const bool ok = finite_float(o.xmag) && o.xmag != 0.0 && finite_float(o.ymag) &&
                            o.ymag != 0.0 && finite_float(o.znear) && o.znear >= 0.0 &&
                            finite_float(o.zfar) && o.zfar > o.znear;
            if (!ok) {
                diag.error(path + "/orthographic",
                           "needs xmag, ymag non-zero, znear >= 0 and zfar > znear");
            }
        } else {
            diag.error(path + "/type", "\"" + cam.type + "\" is not perspective or orthographic");
        }
    }
}

void validate_lights(const tinygltf::Model& model, Diagnostics& diag) {
    for (std::size_t i = 0; i < model.lights.size(); ++i) {
        const tinygltf::Light& light = model.lights[i];
        const std::string path = "/extensions/KHR_lights_punctual/lights/" + std::to_string(i);
        if (light.type != "directional" && light.type != "point" && light.type != "spot") {
            diag.warn(path + "/type", "unknown light type \"" + light.type + "\"; light ignored");
            continue;
        }
        if (!(light.color.empty() || light.color.size() == 3) || !all_finite(light.color)) {
            diag.error(path + "/color", "must be 3 finite numbers");
        }
        if (!finite_float(light.intensity) || light.intensity < 0.0) {
            diag.error(path + "/intensity", "must be a finite number >= 0");
        }
        if (!finite_float(light.range) || light.range < 0.0) {
            diag.error(path + "/range", "must be a finite number > 0");
        }
        if (light.type == "spot") {
            const double inner = light.spot.innerConeAngle;
            const double outer = light.spot.outerConeAngle;
            if (!finite_float(inner) || !finite_float(outer) || inner < 0.0 || inner >= outer ||
                outer > std::numbers::pi / 2.0 + 1e-6) {
                diag.error(path + "/spot", "needs 0 <= innerConeAngle < outerConeAngle <= pi/2");
            }
        }
    }
}

} // namespace

int node_light(const tinygltf::Node& node) {
    auto it = node.extensions.find("KHR_lights_punctual");
    if (it == node.extensions.end() || !it->second.IsObject() || !it->second.Has("light")) {
        return -1;
    }
    const tinygltf::Value& light = it->second.Get("light");
    return light.IsInt() ? light.Get<int>() : -2;
}

void validate_nodes(const tinygltf::Model& model, const LoadOptions& options, Diagnostics& diag) {
    for (std::size_t i = 0; i < model.nodes.size(); ++i) {
        const tinygltf::Node& node = model.nodes[i];
        const std::string path = json_path("nodes", i);
        validate_transform(node, path, diag);
        if (node.mesh != -1 && !valid_index(node.mesh, model.meshes.size())) {
            diag.error(path + "/mesh", "mesh " + std::to_string(node.mesh) + " does not exist");
        }
        if (node.camera != -1 && !valid_index(node.camera, model.cameras.size())) {
            diag.error(path + "/camera",
                       "camera " + std::to_string(node.camera) + " does not exist");
        }
        if (node.skin != -1 && !valid_index(node.skin, model.skins.size())) {
            diag.error(path + "/skin", "skin " + std::to_string(node.skin) + " does not exist");
        }
        const int light = node_light(node);
        if (light != -1 && !valid_index(light, model.lights.size())) {
            diag.error(path + "/extensions/KHR_lights_punctual/light",
                       "light " + std::to_string(light) + " does not exist");
        }
    }
    validate_hierarchy(model, options, diag);
    if (model.defaultScene != -1 && !valid_index(model.defaultScene, model.scenes.size())) {
        diag.error("/scene", "scene " + std::to_string(model.defaultScene) +
                                 " does not exist (the file has " +
                                 std::to_string(model.scenes.size()) + ")");
    }
    validate_cameras(model, diag);
    validate_lights(model, diag);
}

} // namespace ink::assets::detail
