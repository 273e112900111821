#pragma once
// Level files (assets/levels/*.json): objects built from Inkwell's procedural meshes (and, once
// the glTF importer is wired, glTF models), their materials, styles and outlines, the lights and
// the camera. Schema: docs/levels.md.

#include <ink/core/result.hpp>
#include <ink/ecs/entity.hpp>
#include <ink/render/object_look.hpp>

#include <glm/glm.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ink::assets {
struct Model;
}

namespace ink::app {

class App;

/// What a loaded level added to the world.
struct LevelInfo {
    std::string name;
    std::vector<ecs::Entity> entities; ///< every entity the level created
    std::uint64_t triangles = 0;       ///< triangles of all its renderables
    bool has_camera = false;
    glm::vec3 camera_target{0.0f};     ///< what the level's camera looks at (orbit centre)
    std::vector<std::string> warnings; ///< unknown keys and the like
};

/// Loads a level file into the app's world and renderer. Errors name the file, the JSON path
/// and what is wrong ("demo.json: /objects/2/mesh: unknown mesh 'teapot'").
Result<LevelInfo> load_level(App& app, const std::filesystem::path& path);

/// Loads a glTF 2.0 model (.gltf or .glb) into the app: validates it (docs/assets.md),
/// uploads its meshes, materials and textures, and imports its default scene into the world
/// (nodes, cameras, KHR_lights_punctual lights, per-node Inkwell styles from extras).
/// A scene with nothing to draw loads, with a warning.
Result<LevelInfo> load_model(App& app, const std::filesystem::path& path);

/// Each node's look from its effective `extras.inkwell` (nullopt where it has none), read by the
/// style library; `file` names the model in messages. Warnings (unknown keys, each once) are
/// appended to `warnings`.
Result<std::vector<std::optional<render::ObjectLook>>>
parse_node_looks(const render::StyleLibrary& styles, const assets::Model& model,
                 const std::string& file, std::vector<std::string>& warnings);

/// load_level for .json, load_model for .gltf / .glb; other extensions are an error.
Result<LevelInfo> load_scene_file(App& app, const std::filesystem::path& path);

/// The level scripts/run and the capture tool use when none is given.
std::filesystem::path default_level_path();

} // namespace ink::app
