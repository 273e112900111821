#pragma once
// What load_gltf() produces: CPU-side meshes, materials, images and a flattened node graph,
// with no tinygltf type in sight. The renderer uploads meshes, materials and images; the
// scene importer (scene_import.hpp) turns the node graph into entities.

#include <ink/core/json_reader.hpp>
#include <ink/scene/components.hpp>
#include <ink/scene/mesh_data.hpp>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ink::assets {

/// One glTF node. Indices refer to the arrays of the Model that holds it.
struct Node {
    std::string name;
    scene::Transform transform; ///< local TRS; a glTF matrix is decomposed into it
    glm::mat4 world{1.0f};      ///< the parent chain applied (at load time)
    std::int32_t parent = -1;   ///< index into Model::nodes, -1 for a root
    std::vector<std::uint32_t> children;
    /// Model::meshes this node draws, one per glTF primitive, as authored: under a mirroring
    /// (negative-determinant) world matrix the renderer flips the front face, not the loader.
    std::vector<std::uint32_t> meshes;
    std::int32_t camera = -1; ///< index into Model::cameras, -1 for none
    std::int32_t light = -1;  ///< index into Model::lights (KHR_lights_punctual), -1 for none
    /// Effective `extras.inkwell` object: this node's own keys over its nearest ancestor's
    /// (an "outline" object merges key by key; docs/assets.md). Null when neither has one. Its
    /// style and outline are read at import by the application's style library (one parser
    /// for levels, extras and presets), not by the loader.
    nlohmann::json inkwell;
    /// Where each key of `inkwell` came from: relative pointer ("/shades", "/outline/width") to
    /// the JSON pointer of the extras object that set it (for messages).
    std::shared_ptr<const JsonReader::Origins> inkwell_origins;
    /// The node's own `extras` as written (null when it has none; not inherited), for keys that
    /// are the application's rather than Inkwell's (the sample game's `collide` and `spawn`).
    nlohmann::json extras;
};

/// A glTF scene: the nodes at its roots.
struct SceneNodes {
    std::string name;
    std::vector<std::uint32_t> roots; ///< indices into Model::nodes
};

/// A loaded, validated glTF file.
struct Model {
    std::vector<scene::MeshData> meshes;        ///< one per drawable glTF primitive
    std::vector<scene::MaterialData> materials; ///< MeshData::material indexes these
    std::vector<scene::ImageData> images;       ///< decoded base colour images (RGBA8, sRGB)
    std::vector<Node> nodes;
    std::vector<scene::Camera> cameras;
    std::vector<scene::Light> lights;
    /// Never empty: a file without scenes gets one holding every root node.
    std::vector<SceneNodes> scenes;
    std::uint32_t default_scene = 0; ///< index into scenes
    /// Everything skipped or repaired, one line each, as `file: JSON path: message`.
    std::vector<std::string> warnings;
    glm::vec3 bounds_min{0.0f};     ///< world space over the default scene's meshes
    glm::vec3 bounds_max{0.0f};     ///< equal to bounds_min when the scene draws nothing
    std::size_t triangle_count = 0; ///< triangles the default scene draws (instances counted)
};

} // namespace ink::assets
