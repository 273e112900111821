// Materials and textures through the loader, with generated PNGs.
#include <ink/assets/gltf_loader.hpp>
#include <ink/test/gltf_writer.hpp>

#include <gtest/gtest.h>

namespace {

using namespace ink;
using namespace ink::assets;
using namespace ink::assets::fixtures;
using nlohmann::json;

TEST(Materials, FactorsModesAndExtensions) {
    TempDir dir;
    GltfWriter w;
    const int pos = w.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    w.doc["extensionsUsed"] = {"KHR_materials_unlit", "KHR_materials_emissive_strength",
                               "KHR_materials_clearcoat"};
    w.doc["materials"] =
        json::array({{{"name", "mask"},
                      {"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 0.25, 1.0, 0.8}}}},
                      {"alphaMode", "MASK"},
                      {"alphaCutoff", 0.3},
                      {"doubleSided", true},
                      {"emissiveFactor", {1.0, 0.5, 0.0}},
                      {"extensions",
                       {{"KHR_materials_unlit", json::object()},
                        {"KHR_materials_emissive_strength", {{"emissiveStrength", 4.0}}}}}},
                     {{"alphaMode", "BLEND"}}});
    w.mesh({{"attributes", {{"POSITION", pos}}}, {"material", 0}});
    w.mesh({{"attributes", {{"POSITION", pos}}}});
    w.node({{"mesh", 0}});
    w.node({{"mesh", 1}});
    w.scene({0, 1});
    Result<Model> model = load_gltf(w.write_gltf(dir.path(), "m"));
    ASSERT_TRUE(model) << model.error().message;
    ASSERT_EQ(model->materials.size(), 2u);
    const scene::MaterialData& m = model->materials[0];
    EXPECT_EQ(m.name, "mask");
    EXPECT_EQ(m.base_color, glm::vec4(0.5f, 0.25f, 1.0f, 0.8f));
    EXPECT_EQ(m.alpha_mode, scene::AlphaMode::Mask);
    EXPECT_FLOAT_EQ(m.alpha_cutoff, 0.3f);
    EXPECT_TRUE(m.double_sided);
    EXPECT_TRUE(m.unlit);
    EXPECT_EQ(m.emissive, glm::vec3(4.0f, 2.0f, 0.0f));
    EXPECT_EQ(m.base_color_image, -1);
    EXPECT_EQ(model->materials[1].alpha_mode, scene::AlphaMode::Blend);
    EXPECT_FALSE(model->materials[1].unlit);
    EXPECT_EQ(model->meshes[0].material, 0);
    EXPECT_EQ(model->meshes[1].material, -1) << "glTF's default material";
    bool ignored = false;
    for (const std::string& warning : model->warnings) {
        ignored =
            ignored || warning.find("KHR_materials_clearcoat is ignored") != std::string::npos;
    }
    EXPECT_TRUE(ignored);
}

TEST(Materials, BaseColourTextureSamplerAndTransform) {
    TempDir dir;
    GltfWriter w;
    const int pos = w.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int uv = w.uvs({{0, 0}, {1, 0}, {0, 1}});
    const int used = w.image(make_png(4, 2, {0, 255, 0, 128}));
    w.image(make_png(8, 8)); // a normal map nobody samples as base colour: not decoded
    w.textured_material(used);
    auto& info = w.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"];
    info["extensions"]["KHR_texture_transform"] = {
        {"offset", {0.5, 0.25}}, {"scale", {2.0, 3.0}}, {"rotation", 0.5}};
    w.doc["materials"][0]["normalTexture"] = {{"index", 1}};
    w.doc["textures"].push_back({{"source", 1}});
    w.node({{"mesh",
             w.mesh({{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", uv}}}, {"material", 0}})}});
    w.scene({0});
    Result<Model> model = load_gltf(w.write_glb(dir.path(), "t"));
    ASSERT_TRUE(model) << model.error().message;
    ASSERT_EQ(model->images.size(), 1u);
    const scene::ImageData& image = model->images[0];
    EXPECT_EQ(image.width, 4u);
    EXPECT_EQ(image.height, 2u);
    EXPECT_EQ(image.rgba[1], 255);
    EXPECT_EQ(image.rgba[3], 128);
    const scene::MaterialData& m = model->materials[0];
    EXPECT_EQ(m.base_color_image, 0);
    EXPECT_EQ(m.sampler.mag, scene::SamplerData::Filter::Nearest);
    EXPECT_EQ(m.sampler.min, scene::SamplerData::Filter::Nearest);
    EXPECT_TRUE(m.sampler.mipmaps);
    EXPECT_EQ(m.sampler.wrap_u, scene::SamplerData::Wrap::ClampToEdge);
    EXPECT_EQ(m.sampler.wrap_v, scene::SamplerData::Wrap::Repeat);
    EXPECT_EQ(m.uv_offset, glm::vec2(0.5f, 0.25f));
    EXPECT_EQ(m.uv_scale, glm::vec2(2.0f, 3.0f));
    EXPECT_FLOAT_EQ(m.uv_rotation, 0.5f);
    EXPECT_TRUE(model->meshes[0].has_uv);
}

TEST(Materials, MissingImageFileDropsOnlyTheTexture) {
    TempDir dir;
    GltfWriter w;
    const int pos = w.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    w.doc["images"] = json::array({{{"uri", "gone.png"}}});
    w.doc["textures"] = json::array({{{"source", 0}}});
    w.doc["materials"] =
        json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
    w.node({{"mesh", w.mesh({{"attributes", {{"POSITION", pos}}}, {"material", 0}})}});
    w.scene({0});
    Result<Model> model = load_gltf(w.write_gltf(dir.path(), "gone", "gone.bin"));
    ASSERT_TRUE(model) << model.error().message;
    EXPECT_EQ(model->materials[0].base_color_image, -1);
    bool named = false;
    for (const std::string& warning : model->warnings) {
        named = named || warning.find("\"gone.png\": file not found") != std::string::npos;
    }
    EXPECT_TRUE(named) << "the warning names the URI";
}

} // namespace
