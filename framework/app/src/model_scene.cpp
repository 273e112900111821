// glTF models into the App: the loader's CPU data goes to the renderer's pools, then the
// default scene becomes entities.
#include <ink/app/app.hpp>
#include <ink/app/level.hpp>
#include <ink/assets/gltf_loader.hpp>
#include <ink/assets/scene_import.hpp>
#include <ink/core/json_reader.hpp>
#include <ink/core/log.hpp>
#include <ink/render/object_look.hpp>
#include <ink/scene/hierarchy.hpp>

#include <algorithm>
#include <cctype>
#include <string>
#include <utility>
#include <vector>

namespace ink::app {
namespace {

std::string lower_extension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

bool same_sampler(const scene::SamplerData& a, const scene::SamplerData& b) {
    return a.wrap_u == b.wrap_u && a.wrap_v == b.wrap_v && a.mag == b.mag && a.min == b.min &&
           a.mipmaps == b.mipmaps;
}

} // namespace

Result<std::vector<std::optional<render::ObjectLook>>>
parse_node_looks(const render::StyleLibrary& styles, const assets::Model& model,
                 const std::string& file, std::vector<std::string>& warnings) {
    std::vector<std::optional<render::ObjectLook>> looks(model.nodes.size());
    for (std::size_t i = 0; i < model.nodes.size(); ++i) {
        const assets::Node& node = model.nodes[i];
        if (node.inkwell.is_null()) {
            continue;
        }
        std::vector<std::string> unknown;
        JsonReader in(node.inkwell, file, "/nodes/" + std::to_string(i) + "/extras/inkwell",
                      &unknown);
        in.set_origins(node.inkwell_origins);
        auto look = render::parse_look(styles, in, false);
        if (!look) {
            return look.error();
        }
        in.warn_unread();
        for (std::string& w : unknown) {
            // A key a parent set is inherited by its children: say it once.
            if (std::find(warnings.begin(), warnings.end(), w) == warnings.end()) {
                warnings.push_back(std::move(w));
            }
        }
        looks[i] = std::move(*look);
    }
    return looks;
}

Result<LevelInfo> load_model(App& app, const std::filesystem::path& path) {
    auto model = assets::load_gltf(path);
    if (!model) {
        return model.error();
    }
    render::Renderer& renderer = app.renderer();
    LevelInfo info;
    info.name = path.stem().string();
    info.warnings = model->warnings;

    // Each node's look, read once (its parts share it) by the application's style library.
    auto looks = parse_node_looks(app.styles(), *model, path.filename().string(), info.warnings);
    if (!looks) {
        return looks.error();
    }

    // One texture per (image, sampler) pair the materials use.
    std::vector<std::pair<std::pair<std::int32_t, scene::SamplerData>, TextureHandle>> textures;
    std::vector<MaterialHandle> materials;
    materials.reserve(model->materials.size());
    for (const scene::MaterialData& m : model->materials) {
        TextureHandle texture;
        const std::int32_t image = m.base_color_image;
        if (image >= 0 && static_cast<std::size_t>(image) < model->images.size()) {
            auto found = std::find_if(textures.begin(), textures.end(), [&](const auto& t) {
                return t.first.first == image && same_sampler(t.first.second, m.sampler);
            });
            if (found != textures.end()) {
                texture = found->second;
            } else {
                auto uploaded = renderer.add_texture(model->images[static_cast<std::size_t>(image)],
                                                     true, m.sampler);
                if (!uploaded) {
                    return uploaded.error();
                }
                texture = *uploaded;
                textures.push_back({{image, m.sampler}, texture});
            }
        }
        auto handle = renderer.add_material(m, texture);
        if (!handle) {
            return handle.error();
        }
        materials.push_back(*handle);
    }
    std::vector<MeshHandle> meshes;
    meshes.reserve(model->meshes.size());
    for (const scene::MeshData& mesh : model->meshes) {
        if (mesh.vertices.empty() || mesh.indices.empty()) {
            meshes.push_back(MeshHandle{}); // nothing to draw; import skips invalid handles
            continue;
        }
        auto handle = renderer.add_mesh(mesh);
        if (!handle) {
            return handle.error();
        }
        meshes.push_back(*handle);
    }
    assets::ModelHandles handles{meshes, materials, renderer.default_material()};
    auto imported =
        assets::import_scene(app.world(), *model, handles, std::nullopt,
                             [&looks](ecs::World& world, ecs::Entity e, std::uint32_t node) {
                                 if ((*looks)[node]) {
                                     render::apply_look(*(*looks)[node], world, e);
                                 }
                             });
    if (!imported) {
        return imported.error();
    }
    info.entities = scene::subtree(app.world(), imported->root);
    info.triangles = model->triangle_count;
    info.has_camera = imported->camera != ecs::NULL_ENTITY;
    info.camera_target = (model->bounds_min + model->bounds_max) * 0.5f;
    if (model->triangle_count == 0) {
        info.warnings.push_back(path.filename().string() +
                                ": the scene draws nothing; rendering the background");
    }
    for (const std::string& w : info.warnings) {
        log::warn("assets", "{}", w);
    }
    return info;
}

Result<LevelInfo> load_scene_file(App& app, const std::filesystem::path& path) {
    const std::string ext = lower_extension(path);
    if (ext == ".json") {
        return load_level(app, path);
    }
    if (ext == ".gltf" || ext == ".glb") {
        return load_model(app, path);
    }
    return error(ErrorKind::InvalidInput,
                 path.string() + ": unknown scene type (expected .json, .gltf or .glb)");
}

} // namespace ink::app
