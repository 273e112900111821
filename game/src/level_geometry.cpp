#include "level_geometry.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <optional>
#include <utility>

namespace ink::game {
namespace {

// The game's keys of one node's extras; an error names the key's JSON path.
struct GameExtras {
    std::optional<bool> collide;
    bool spawn = false;
};

Result<GameExtras> game_extras(const assets::Node& node, std::size_t index,
                               const std::string& file) {
    GameExtras out;
    const nlohmann::json& extras = node.extras;
    if (!extras.is_object()) {
        return out; // extras that are not an object carry no keys of ours
    }
    const std::string path = file + ": /nodes/" + std::to_string(index) + "/extras/";
    if (const auto it = extras.find("collide"); it != extras.end()) {
        if (!it->is_boolean()) {
            return error(ErrorKind::InvalidInput, path + "collide: must be true or false");
        }
        out.collide = it->get<bool>();
    }
    if (const auto it = extras.find("spawn"); it != extras.end()) {
        if (!it->is_boolean()) {
            return error(ErrorKind::InvalidInput, path + "spawn: must be true or false");
        }
        out.spawn = it->get<bool>();
    }
    return out;
}

} // namespace

Result<LevelGeometry> level_geometry(const assets::Model& model, const std::string& file) {
    LevelGeometry out;
    bool have_spawn = false;
    // Depth first in file order, each node with whether its ancestors collide.
    std::vector<std::pair<std::uint32_t, bool>> stack;
    const assets::SceneNodes& scene = model.scenes[model.default_scene];
    for (auto it = scene.roots.rbegin(); it != scene.roots.rend(); ++it) {
        stack.emplace_back(*it, true);
    }
    while (!stack.empty()) {
        const auto [index, inherited] = stack.back();
        stack.pop_back();
        if (index >= model.nodes.size()) {
            continue;
        }
        const assets::Node& node = model.nodes[index];
        auto extras = game_extras(node, index, file);
        if (!extras) {
            return extras.error();
        }
        const bool collide = extras->collide.value_or(inherited);
        if (!have_spawn && (extras->spawn || node.name == "spawn")) {
            have_spawn = true;
            out.spawn = glm::vec3(node.world[3]);
            const glm::vec3 forward = -glm::vec3(node.world[2]);
            out.spawn_yaw_deg = std::abs(forward.x) + std::abs(forward.z) > 1e-6f
                                    ? glm::degrees(std::atan2(-forward.x, -forward.z))
                                    : 0.0f;
            out.spawn_node = node.name;
        }
        if (!node.meshes.empty()) {
            ++(collide ? out.colliding_nodes : out.ignored_nodes);
        }
        if (collide) {
            for (const std::uint32_t m : node.meshes) {
                const scene::MeshData& mesh = model.meshes[m];
                const auto base = static_cast<std::uint32_t>(out.vertices.size());
                for (const scene::Vertex& v : mesh.vertices) {
                    out.vertices.push_back(glm::vec3(node.world * glm::vec4(v.position, 1.0f)));
                }
                for (const std::uint32_t i : mesh.indices) {
                    out.indices.push_back(base + i);
                }
            }
        }
        for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) {
            stack.emplace_back(*it, collide);
        }
    }
    if (!have_spawn) {
        return error(ErrorKind::InvalidInput,
                     file + ": no spawn point (a node named 'spawn' or with extras "
                            "\"spawn\": true)");
    }
    return out;
}

} // namespace ink::game
