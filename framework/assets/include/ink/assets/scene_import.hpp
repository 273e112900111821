#pragma once
// Turns a loaded Model's scene into entities: one root entity for the scene, one entity per
// glTF node (Transform, Name, Parent/Children, and Camera, Light where the node has them; its
// look through a callback), Renderables for its primitives. WorldTransform comes from transform
// propagation.

#include <ink/assets/model.hpp>
#include <ink/core/handle.hpp>
#include <ink/core/result.hpp>
#include <ink/ecs/world.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

namespace ink::assets {

/// The renderer's handles for a Model, index for index: the renderer uploads Model::meshes and
/// Model::materials, then passes what it got back here.
struct ModelHandles {
    std::span<const MeshHandle> meshes;        ///< one per Model::meshes
    std::span<const MaterialHandle> materials; ///< one per Model::materials
    /// For meshes whose material is -1 (glTF's default material).
    MaterialHandle default_material{};
};

/// What import_scene() created.
struct ImportedScene {
    ecs::Entity root = ecs::NULL_ENTITY; ///< identity Transform; the scene's root nodes hang off it
    /// The entity of each Model::nodes element; NULL_ENTITY for nodes not in the scene.
    std::vector<ecs::Entity> nodes;
    /// The camera to render with: the first camera node in depth-first order (the only one
    /// whose Camera::active is true), NULL_ENTITY when the scene has none.
    ecs::Entity camera = ecs::NULL_ENTITY;
};

/// Called for every drawing entity a node creates (the node itself, and each per-primitive
/// child), with the node's index: gives it the node's look (Node::inkwell, parsed by the
/// application's style library).
using NodeLookFn = std::function<void(ecs::World&, ecs::Entity, std::uint32_t node)>;

/// Creates the entities of `scene` (default: Model::default_scene). A node drawing one
/// primitive gets its Renderable itself; a node drawing several gets one child entity per
/// primitive (identity Transform; `look` is called for it and for the node). InvalidInput when
/// the handle spans do not match the model or the scene index is out of range; nothing is
/// created then.
Result<ImportedScene> import_scene(ecs::World& world, const Model& model,
                                   const ModelHandles& handles,
                                   std::optional<std::uint32_t> scene = std::nullopt,
                                   const NodeLookFn& look = {});

} // namespace ink::assets
