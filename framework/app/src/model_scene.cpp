// glTF models into the App: the loader's CPU data goes to the renderer's pools, then the
// default scene becomes entities.
#include <ink/app/app.hpp>
#include <ink/app/level.hpp>
#include <ink/assets/gltf_loader.hpp>
#include <ink/assets/scene_import.hpp>
#include <ink/core/log.hpp>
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

Result<LevelInfo> load_model(App& app, const std::filesystem::path& path) {
    auto model = assets::load_gltf(path);
    if (!model) {
        return model.error();
    }
    return add_model(app, *model, path);
}

Result<LevelInfo> add_model(App& app, const assets::Model& model,
                            const std::filesystem::path& path) {
    render::Renderer& renderer = app.renderer();
    LevelInfo info;
    info.name = path.stem().string();
    info.warnings = model.warnings;

    // One texture per (image, sampler) pair the materials use.
    std::vector<std::pair<std::pair<std::int32_t, scene::SamplerData>, TextureHandle>> textures;
    std::vector<MaterialHandle> materials;
    materials.reserve(model.materials.size());
    for (const scene::MaterialData& m : model.materials) {
        TextureHandle texture;
        const std::int32_t image = m.base_color_image;
        if (image >= 0 && static_cast<std::size_t>(image) < model.images.size()) {
            auto found = std::find_if(textures.begin(), textures.end(), [&](const auto& t) {
                return t.first.first == image && same_sampler(t.first.second, m.sampler);
            });
            if (found != textures.end()) {
                texture = found->second;
            } else {
                auto uploaded = renderer.add_texture(model.images[static_cast<std::size_t>(image)],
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
    meshes.reserve(model.meshes.size());
    for (const scene::MeshData& mesh : model.meshes) {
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
    auto imported = assets::import_scene(app.world(), model, handles);
    if (!imported) {
        return imported.error();
    }
    info.entities = scene::subtree(app.world(), imported->root);
    info.triangles = model.triangle_count;
    info.has_camera = imported->camera != ecs::NULL_ENTITY;
    info.camera_target = (model.bounds_min + model.bounds_max) * 0.5f;
    if (model.triangle_count == 0) {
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
