#include <ink/assets/scene_import.hpp>
#include <ink/core/check.hpp>
#include <ink/scene/components.hpp>
#include <ink/scene/hierarchy.hpp>

#include <string>

namespace ink::assets {
namespace {

struct Importer {
    ecs::World& world;
    const Model& model;
    const ModelHandles& handles;
    ImportedScene& out;
    const NodeLookFn& look;

    void attach_look(ecs::Entity e, std::uint32_t node) {
        if (look) {
            look(world, e, node);
        }
    }

    scene::Renderable renderable(std::uint32_t mesh) const {
        INK_CHECK(mesh < model.meshes.size(), "import_scene: node mesh index out of range");
        const std::int32_t material = model.meshes[mesh].material;
        INK_CHECK(material < static_cast<std::int32_t>(model.materials.size()),
                  "import_scene: mesh material index out of range");
        return scene::Renderable{handles.meshes[mesh],
                                 material >= 0
                                     ? handles.materials[static_cast<std::size_t>(material)]
                                     : handles.default_material,
                                 true};
    }

    ecs::Entity create_node(std::uint32_t index, ecs::Entity parent) {
        const Node& node = model.nodes[index];
        const ecs::Entity e = world.create();
        world.emplace<scene::Transform>(e, node.transform);
        world.emplace<scene::Name>(e, node.name);
        (void)scene::set_parent(world, e, parent); // a fresh entity cannot form a cycle
        INK_CHECK(node.camera < static_cast<std::int32_t>(model.cameras.size()) &&
                      node.light < static_cast<std::int32_t>(model.lights.size()),
                  "import_scene: node camera or light index out of range");
        if (node.camera >= 0) {
            scene::Camera camera = model.cameras[static_cast<std::size_t>(node.camera)];
            camera.active = out.camera.is_null();
            if (camera.active) {
                out.camera = e;
            }
            world.emplace<scene::Camera>(e, camera);
        }
        if (node.light >= 0) {
            world.emplace<scene::Light>(e, model.lights[static_cast<std::size_t>(node.light)]);
        }
        if (node.meshes.size() == 1) {
            world.emplace<scene::Renderable>(e, renderable(node.meshes.front()));
            attach_look(e, index);
        } else {
            if (!node.meshes.empty()) {
                attach_look(e, index); // also on the node, so game code finds it there
            }
            for (std::size_t i = 0; i < node.meshes.size(); ++i) {
                const ecs::Entity part = world.create();
                world.emplace<scene::Transform>(part);
                world.emplace<scene::Name>(part, node.name + " #" + std::to_string(i));
                world.emplace<scene::Renderable>(part, renderable(node.meshes[i]));
                attach_look(part, index);
                (void)scene::set_parent(world, part, e);
            }
        }
        out.nodes[index] = e;
        return e;
    }
};

} // namespace

Result<ImportedScene> import_scene(ecs::World& world, const Model& model,
                                   const ModelHandles& handles,
                                   std::optional<std::uint32_t> scene_index,
                                   const NodeLookFn& look) {
    const std::uint32_t which = scene_index.value_or(model.default_scene);
    if (which >= model.scenes.size()) {
        return ink::error(ErrorKind::InvalidInput,
                          "import_scene: scene " + std::to_string(which) + " does not exist");
    }
    if (handles.meshes.size() != model.meshes.size() ||
        handles.materials.size() != model.materials.size()) {
        return ink::error(ErrorKind::InvalidInput,
                          "import_scene: " + std::to_string(handles.meshes.size()) + " mesh and " +
                              std::to_string(handles.materials.size()) +
                              " material handles for a model with " +
                              std::to_string(model.meshes.size()) + " and " +
                              std::to_string(model.materials.size()));
    }
    const SceneNodes& scene = model.scenes[which];
    ImportedScene out;
    out.nodes.assign(model.nodes.size(), ecs::NULL_ENTITY);
    out.root = world.create();
    world.emplace<scene::Transform>(out.root);
    world.emplace<scene::Name>(out.root, scene.name.empty() ? std::string("scene") : scene.name);

    Importer importer{world, model, handles, out, look};
    // Depth-first, children in file order, without recursion (depth is bounded by the loader
    // but need not be by a hand-built Model).
    std::vector<std::pair<std::uint32_t, ecs::Entity>> stack;
    for (auto it = scene.roots.rbegin(); it != scene.roots.rend(); ++it) {
        stack.emplace_back(*it, out.root);
    }
    while (!stack.empty()) {
        const auto [index, parent] = stack.back();
        stack.pop_back();
        if (index >= model.nodes.size() || !out.nodes[index].is_null()) {
            continue; // a hand-built Model may repeat a node: create it once
        }
        const ecs::Entity e = importer.create_node(index, parent);
        const auto& children = model.nodes[index].children;
        for (auto it = children.rbegin(); it != children.rend(); ++it) {
            stack.emplace_back(*it, e);
        }
    }
    return out;
}

} // namespace ink::assets
