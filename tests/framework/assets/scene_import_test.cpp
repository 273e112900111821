// Import of a loaded glTF scene into the ECS.
#include <ink/assets/gltf_loader.hpp>
#include <ink/assets/scene_import.hpp>
#include <ink/scene/hierarchy.hpp>
#include <ink/scene/transform_system.hpp>
#include <ink/test/gltf_writer.hpp>

#include <gtest/gtest.h>

namespace {

using namespace ink;
using namespace ink::assets;
using namespace ink::assets::fixtures;
using nlohmann::json;

class SceneImport : public ::testing::Test {
  protected:
    void SetUp() override {
        GltfWriter w;
        const int pos = w.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
        w.doc["materials"] = json::array({{{"name", "red"}}, {{"name", "blue"}}});
        w.doc["meshes"] = json::array({{{"primitives",
                                         {{{"attributes", {{"POSITION", pos}}}, {"material", 0}},
                                          {{"attributes", {{"POSITION", pos}}}, {"material", 1}}}}},
                                       {{"primitives", {{{"attributes", {{"POSITION", pos}}}}}}}});
        w.doc["cameras"] = json::array(
            {{{"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"znear", 0.1}}}}});
        w.doc["extensionsUsed"] = {"KHR_lights_punctual"};
        w.doc["extensions"]["KHR_lights_punctual"]["lights"] = json::array({{{"type", "point"}}});
        w.node({{"name", "root"}, {"translation", {1, 2, 3}}, {"children", {1, 2, 3, 4, 5}}});
        w.node({{"name", "two parts"},
                {"mesh", 0},
                {"extras", {{"inkwell", {{"style", "cel-rgb"}, {"outline", "edges"}}}}}});
        w.node({{"name", "eye"}, {"camera", 0}, {"rotation", {0, 0.7071068, 0, 0.7071068}}});
        w.node({{"name", "lamp"}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
        w.node({{"name", "mirror"}, {"mesh", 1}, {"scale", {-1, 1, 1}}});
        w.node({{"name", "second eye"}, {"camera", 0}});
        w.node({{"name", "not in the scene"}, {"mesh", 1}});
        w.scene({0});
        w.doc["scenes"][0]["name"] = "level";
        Result<Model> loaded = load_gltf(w.write_glb(dir.path(), "scene"));
        ASSERT_TRUE(loaded) << loaded.error().message;
        model = std::move(*loaded);
        for (std::uint32_t i = 0; i < model.meshes.size(); ++i) {
            meshes.push_back(MeshHandle{100 + i, 1});
        }
        for (std::uint32_t i = 0; i < model.materials.size(); ++i) {
            materials.push_back(MaterialHandle{200 + i, 1});
        }
    }

    ModelHandles handles() const { return {meshes, materials, MaterialHandle{999, 1}}; }

    TempDir dir;
    Model model;
    std::vector<MeshHandle> meshes;
    std::vector<MaterialHandle> materials;
};

TEST_F(SceneImport, NodesBecomeEntitiesWithTheirComponents) {
    ecs::World world;
    // The look callback tags each drawing entity with the node it came from.
    Result<ImportedScene> imported = import_scene(
        world, model, handles(), std::nullopt,
        [](ecs::World& w, ecs::Entity e, std::uint32_t node) {
            w.emplace<scene::Style>(e, scene::Style{static_cast<scene::StyleId>(node)});
        });
    ASSERT_TRUE(imported) << imported.error().message;
    const ImportedScene& s = *imported;
    EXPECT_EQ(world.get<scene::Name>(s.root).value, "level");
    EXPECT_EQ(model.nodes[1].inkwell, (json{{"style", "cel-rgb"}, {"outline", "edges"}}))
        << "the node's look is kept for the application's style library";
    ASSERT_EQ(s.nodes.size(), 7u);
    EXPECT_TRUE(s.nodes[6].is_null()) << "nodes outside the scene are not imported";
    // 1 scene root + 6 nodes + 2 primitive parts of "two parts".
    EXPECT_EQ(world.size(), 9u);

    const ecs::Entity root = s.nodes[0];
    EXPECT_EQ(scene::parent_of(world, root), s.root);
    EXPECT_EQ(world.get<scene::Transform>(root).translation, glm::vec3(1, 2, 3));
    for (int i = 1; i <= 5; ++i) {
        EXPECT_EQ(scene::parent_of(world, s.nodes[static_cast<std::size_t>(i)]), root);
    }

    const ecs::Entity parts = s.nodes[1];
    EXPECT_FALSE(world.has<scene::Renderable>(parts));
    const auto& children = world.get<scene::Children>(parts).entities;
    ASSERT_EQ(children.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        const scene::Renderable& r = world.get<scene::Renderable>(children[i]);
        EXPECT_EQ(r.mesh, meshes[model.nodes[1].meshes[i]]);
        EXPECT_EQ(r.material, materials[i]);
        EXPECT_EQ(world.get<scene::Style>(children[i]).id, 1u) << "each part gets node 1's look";
    }

    EXPECT_EQ(s.camera, s.nodes[2]);
    EXPECT_TRUE(world.get<scene::Camera>(s.nodes[2]).active);
    EXPECT_FALSE(world.get<scene::Camera>(s.nodes[5]).active) << "only the first camera is active";
    EXPECT_FLOAT_EQ(world.get<scene::Camera>(s.nodes[2]).yfov, 0.7f);
    EXPECT_TRUE(world.has<scene::Light>(s.nodes[3]));

    // The mirrored node draws the authored mesh (the renderer flips its front face), with the
    // default material.
    const scene::Renderable& mirror = world.get<scene::Renderable>(s.nodes[4]);
    EXPECT_EQ(mirror.mesh, meshes[model.nodes[4].meshes[0]]);
    EXPECT_EQ(model.nodes[4].meshes[0], model.nodes[6].meshes[0]);
    EXPECT_EQ(mirror.material, (MaterialHandle{999, 1}));
    EXPECT_EQ(world.get<scene::Style>(s.nodes[4]).id, 4u);
    EXPECT_TRUE(model.nodes[4].inkwell.is_null()) << "no inkwell extras";
    EXPECT_FALSE(world.has<scene::Style>(s.nodes[2])) << "a camera node draws nothing";
}

TEST_F(SceneImport, PropagatedWorldMatricesMatchTheLoader) {
    ecs::World world;
    Result<ImportedScene> imported = import_scene(world, model, handles());
    ASSERT_TRUE(imported);
    scene::propagate_transforms(world);
    for (std::size_t i = 0; i < 6; ++i) {
        const glm::mat4& got = world.get<scene::WorldTransform>(imported->nodes[i]).matrix;
        for (int c = 0; c < 4; ++c) {
            for (int r = 0; r < 4; ++r) {
                EXPECT_NEAR(got[c][r], model.nodes[i].world[c][r], 1e-5f) << model.nodes[i].name;
            }
        }
    }
}

TEST_F(SceneImport, MismatchedHandlesCreateNothing) {
    ecs::World world;
    std::vector<MeshHandle> short_list(meshes.begin(), meshes.end() - 1);
    Result<ImportedScene> bad = import_scene(world, model, {short_list, materials});
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().kind, ErrorKind::InvalidInput);
    EXPECT_FALSE(import_scene(world, model, handles(), 7));
    EXPECT_EQ(world.size(), 0u);
}

} // namespace
