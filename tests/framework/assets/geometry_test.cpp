// Geometry through the loader: triangulation, generated and outline normals, NaN handling,
// negative-determinant nodes, bounds, cameras and lights. All files are generated.
#include <ink/assets/gltf_loader.hpp>
#include <ink/test/gltf_writer.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <tuple>

namespace {

using namespace ink;
using namespace ink::assets;
using namespace ink::assets::fixtures;
using nlohmann::json;

void expect_near(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

bool warned(const Model& model, const std::string& fragment) {
    for (const std::string& w : model.warnings) {
        if (w.find(fragment) != std::string::npos) {
            return true;
        }
    }
    return false;
}

class Geometry : public ::testing::Test {
  protected:
    Model load(const GltfWriter& w) {
        Result<Model> model = load_gltf(w.write_glb(dir.path(), "g"));
        EXPECT_TRUE(model) << model.error().message;
        return model ? std::move(*model) : Model{};
    }
    TempDir dir;
};

TEST_F(Geometry, NormalsAreGeneratedWhenMissing) {
    const Cube cube = split_cube();
    GltfWriter w;
    const int pos = w.positions(cube.positions);
    const int idx = w.indices(cube.indices);
    w.node({{"mesh", w.mesh({{"attributes", {{"POSITION", pos}}}, {"indices", idx}})}});
    w.scene({0});
    const Model model = load(w);
    ASSERT_EQ(model.meshes.size(), 1u);
    const scene::MeshData& mesh = model.meshes[0];
    EXPECT_FALSE(mesh.has_uv);
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const glm::vec3 a = mesh.vertices[mesh.indices[t]].position;
        const glm::vec3 face =
            glm::normalize(glm::cross(mesh.vertices[mesh.indices[t + 1]].position - a,
                                      mesh.vertices[mesh.indices[t + 2]].position - a));
        for (int k = 0; k < 3; ++k) {
            expect_near(mesh.vertices[mesh.indices[t + static_cast<std::size_t>(k)]].normal, face);
        }
    }
    // Outline normals: one per corner, the same for all three split vertices.
    std::map<std::tuple<float, float, float>, glm::vec3> corner;
    for (const scene::Vertex& v : mesh.vertices) {
        auto [it, fresh] =
            corner.try_emplace({v.position.x, v.position.y, v.position.z}, v.outline_normal);
        EXPECT_EQ(it->second, v.outline_normal);
        expect_near(v.outline_normal, glm::normalize(v.position));
    }
    EXPECT_EQ(corner.size(), 8u);
    expect_near(mesh.bounds_min, glm::vec3(-0.5f));
    expect_near(mesh.bounds_max, glm::vec3(0.5f));
}

// World-space winding agrees with the world-space normal for every triangle a node draws, once
// the renderer's front-face flip for mirroring nodes (negative determinant) is applied.
void expect_front_faces_outward(const Model& model, const Node& node) {
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(node.world)));
    const float flip = glm::determinant(glm::mat3(node.world)) < 0.0f ? -1.0f : 1.0f;
    for (std::uint32_t m : node.meshes) {
        const scene::MeshData& mesh = model.meshes[m];
        for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
            glm::vec3 p[3];
            for (int k = 0; k < 3; ++k) {
                p[k] = glm::vec3(
                    node.world *
                    glm::vec4(mesh.vertices[mesh.indices[t + static_cast<std::size_t>(k)]].position,
                              1.0f));
            }
            const glm::vec3 winding = glm::cross(p[1] - p[0], p[2] - p[0]);
            const glm::vec3 normal = normal_matrix * mesh.vertices[mesh.indices[t]].normal;
            EXPECT_GT(flip * glm::dot(winding, normal), 0.0f) << node.name << " draws a back face";
        }
    }
}

// Issue 13: mirroring nodes draw the authored mesh (no reversed copy): the renderer flips the
// front face from the world matrix, and flipping in both places drew the inside faces.
TEST_F(Geometry, NegativeScaleNodesShareTheAuthoredMesh) {
    GltfWriter w;
    const int pos = w.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int nrm = w.normals({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
    const int mesh = w.mesh({{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}}});
    w.node({{"name", "plain"}, {"mesh", mesh}});
    w.node({{"name", "mirrored"}, {"mesh", mesh}, {"scale", {-1, 1, 1}}});
    w.node({{"name", "matrix"},
            {"mesh", mesh},
            {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -2, 0, 0, 0, 0, 1}}});
    w.node({{"name", "twice"}, {"children", {4}}, {"scale", {1, -1, 1}}});
    w.node({{"name", "twice child"}, {"mesh", mesh}, {"scale", {-1, 1, 1}}});
    w.scene({0, 1, 2, 3});
    const Model model = load(w);
    ASSERT_EQ(model.nodes.size(), 5u);
    for (const Node& node : model.nodes) {
        expect_front_faces_outward(model, node);
    }
    EXPECT_EQ(model.meshes.size(), 1u) << "no mirrored copies";
    EXPECT_EQ(model.nodes[1].meshes, model.nodes[0].meshes);
    EXPECT_EQ(model.nodes[2].meshes, model.nodes[0].meshes);
    EXPECT_EQ(model.nodes[4].meshes, model.nodes[0].meshes);
    EXPECT_LT(glm::determinant(glm::mat3(model.nodes[1].world)), 0.0f);
    EXPECT_GT(glm::determinant(glm::mat3(model.nodes[4].world)), 0.0f) << "two mirrors cancel";
    EXPECT_LT(model.nodes[2].transform.scale.x * model.nodes[2].transform.scale.y *
                  model.nodes[2].transform.scale.z,
              0.0f);
}

TEST_F(Geometry, StripsFansPointsAndLines) {
    GltfWriter w;
    const int pos = w.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}});
    for (int mode : {0, 1, 2, 3, 4, 5, 6}) {
        w.node({{"mesh", w.mesh({{"attributes", {{"POSITION", pos}}}, {"mode", mode}})}});
    }
    w.scene({0, 1, 2, 3, 4, 5, 6});
    const Model model = load(w);
    ASSERT_EQ(model.meshes.size(), 3u);            // points, lines, loop and strip skipped
    EXPECT_EQ(model.meshes[0].indices.size(), 3u); // list: 5 vertices -> 1 triangle
    EXPECT_EQ(model.meshes[1].indices.size(), 9u); // strip: 3 triangles
    EXPECT_EQ(model.meshes[2].indices.size(), 9u); // fan: 3 triangles
    EXPECT_TRUE(warned(model, "points and lines are not drawn"));
    EXPECT_TRUE(warned(model, "not a multiple of 3"));
    EXPECT_EQ(model.triangle_count, 7u);
}

TEST_F(Geometry, NonFiniteVertexData) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    GltfWriter w;
    const int good = w.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int bad = w.positions({{0, 0, 0}, {inf, 0, 0}, {0, 1, 0}});
    const int bad_normals = w.normals({{0, 0, 1}, {nan, 0, 1}, {0, 0, 1}});
    const int bad_uv = w.uvs({{0, 0}, {nan, 0}, {1, 1}});
    w.doc["meshes"].push_back(
        {{"primitives",
          {{{"attributes", {{"POSITION", bad}}}},
           {{"attributes",
             {{"POSITION", good}, {"NORMAL", bad_normals}, {"TEXCOORD_0", bad_uv}}}}}}});
    w.node({{"mesh", 0}});
    w.scene({0});
    const Model model = load(w);
    ASSERT_EQ(model.meshes.size(), 1u) << "the primitive with infinite positions is dropped";
    EXPECT_TRUE(warned(model, "/meshes/0/primitives/0/attributes/POSITION"));
    EXPECT_TRUE(warned(model, "regenerated"));
    EXPECT_TRUE(warned(model, "UVs dropped"));
    EXPECT_FALSE(model.meshes[0].has_uv);
    for (const scene::Vertex& v : model.meshes[0].vertices) {
        expect_near(v.normal, {0, 0, 1});
        EXPECT_TRUE(std::isfinite(v.outline_normal.x));
    }
}

TEST_F(Geometry, InterleavedNormalizedAndBounds) {
    // Interleaved position + normalized UNSIGNED_BYTE UV (stride 16) in one view.
    GltfWriter w;
    std::vector<std::uint8_t> interleaved;
    const glm::vec3 positions[3] = {{0, 0, 0}, {2, 0, 0}, {0, 4, 0}};
    const std::uint8_t uvs[3][2] = {{0, 0}, {255, 0}, {0, 51}};
    for (int i = 0; i < 3; ++i) {
        const auto* p = reinterpret_cast<const std::uint8_t*>(&positions[i]);
        interleaved.insert(interleaved.end(), p, p + 12);
        interleaved.insert(interleaved.end(), {uvs[i][0], uvs[i][1], 0, 0});
    }
    const int view = w.view(interleaved, 16);
    const int pos = w.accessor(view, FLOAT, 3, "VEC3");
    const int uv = w.accessor(view, UBYTE, 3, "VEC2", 12, true);
    const int mesh = w.mesh({{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", uv}}}});
    w.node({{"mesh", mesh}, {"translation", {10, 0, 0}}});
    w.node({{"mesh", mesh}, {"translation", {-10, 0, 0}}});
    w.scene({0, 1});
    const Model model = load(w);
    ASSERT_EQ(model.meshes.size(), 1u);
    const scene::MeshData& m = model.meshes[0];
    EXPECT_TRUE(m.has_uv);
    EXPECT_FLOAT_EQ(m.vertices[1].uv.x, 1.0f);
    EXPECT_FLOAT_EQ(m.vertices[2].uv.y, 0.2f);
    expect_near(m.vertices[2].position, {0, 4, 0});
    expect_near(m.bounds_max, {2, 4, 0});
    expect_near(model.bounds_min, {-10, 0, 0});
    expect_near(model.bounds_max, {12, 4, 0});
    EXPECT_EQ(model.triangle_count, 2u) << "each instance counts";
}

TEST_F(Geometry, CamerasLightsAndMatrices) {
    GltfWriter w;
    w.doc["cameras"] = json::array(
        {{{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}}}},
         {{"type", "orthographic"},
          {"orthographic", {{"xmag", 2.0}, {"ymag", 3.0}, {"znear", 0.0}, {"zfar", 50.0}}}}});
    w.doc["extensionsUsed"] = {"KHR_lights_punctual"};
    w.doc["extensions"]["KHR_lights_punctual"]["lights"] =
        json::array({{{"type", "spot"},
                      {"color", {1.0, 0.5, 0.25}},
                      {"intensity", 40.0},
                      {"range", 9.0},
                      {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.6}}}},
                     {{"type", "directional"}, {"intensity", 2.0}}});
    w.node({{"camera", 0}, {"translation", {0, 0, 5}}});
    w.node({{"camera", 1}, {"matrix", {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 2, 3, 1}}});
    w.node({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    w.node({{"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
    w.scene({0, 1, 2, 3});
    const Model model = load(w);
    ASSERT_EQ(model.cameras.size(), 2u);
    EXPECT_EQ(model.cameras[0].projection, scene::Projection::Perspective);
    EXPECT_FLOAT_EQ(model.cameras[0].yfov, 0.5f);
    EXPECT_FLOAT_EQ(model.cameras[0].zfar, 0.0f); // infinite
    EXPECT_EQ(model.cameras[1].projection, scene::Projection::Orthographic);
    EXPECT_FLOAT_EQ(model.cameras[1].ymag, 3.0f);
    EXPECT_EQ(model.nodes[1].camera, 1);
    expect_near(model.nodes[1].transform.translation, {1, 2, 3});
    expect_near(model.nodes[1].transform.scale, {2, 2, 2});
    ASSERT_EQ(model.lights.size(), 2u);
    EXPECT_EQ(model.lights[0].type, scene::LightType::Spot);
    expect_near(model.lights[0].diffuse, {1.0f, 0.5f, 0.25f});
    EXPECT_FLOAT_EQ(model.lights[0].falloff_k, 40.0f);
    EXPECT_FLOAT_EQ(model.lights[0].range, 9.0f);
    EXPECT_FLOAT_EQ(model.lights[0].outer_cone, 0.6f);
    EXPECT_EQ(model.lights[1].type, scene::LightType::Directional);
    expect_near(model.lights[1].diffuse, {2, 2, 2});
    EXPECT_EQ(model.nodes[2].light, 0);
    EXPECT_EQ(model.nodes[3].light, 1);
    EXPECT_TRUE(warned(model, "draws nothing"));
}

// Issue 13: KHR_mesh_quantization, as gltfpack writes it: integer positions, normals and UVs,
// normalized or not, 4-byte aligned elements, the node's transform doing the dequantization.
TEST_F(Geometry, MeshQuantizationIsDequantizedByTheNode) {
    auto bytes = [](const auto& values) {
        const auto* p = reinterpret_cast<const std::uint8_t*>(values.data());
        return std::vector<std::uint8_t>(p, p + values.size() * sizeof(values[0]));
    };
    GltfWriter w;
    w.doc["extensionsUsed"] = {"KHR_mesh_quantization"};
    w.doc["extensionsRequired"] = {"KHR_mesh_quantization"};
    // SHORT positions (not normalized), BYTE normalized normals, USHORT normalized UVs.
    const std::vector<std::int16_t> shorts = {0, 0, 0, 0, 1000, 0, 0, 0, 0, 2000, 0, 0};
    const std::vector<std::int8_t> normals = {0, 0, 127, 0, 0, 0, 127, 0, 0, 0, 127, 0};
    const std::vector<std::uint16_t> uvs = {0, 0, 65535, 0, 0, 65535};
    const int pos = w.accessor(w.view(bytes(shorts), 8), SHORT, 3, "VEC3");
    w.doc["accessors"][pos]["min"] = {0, 0, 0};
    w.doc["accessors"][pos]["max"] = {1000, 2000, 0};
    const int nrm = w.accessor(w.view(bytes(normals), 4), BYTE, 3, "VEC3", 0, true);
    const int uv = w.accessor(w.view(bytes(uvs)), USHORT, 3, "VEC2", 0, true);
    // UNSIGNED_BYTE normalized positions, SHORT normalized normals, BYTE (integer) UVs.
    const std::vector<std::uint8_t> ubytes = {0, 0, 0, 0, 255, 0, 0, 0, 0, 255, 0, 0};
    const std::vector<std::int16_t> snormals = {0, 32767, 0, 0, 0, 32767, 0, 0, 0, 32767, 0, 0};
    const std::vector<std::int8_t> buvs = {0, 0, 3, 0, 0, -2};
    const int pos2 = w.accessor(w.view(ubytes, 4), UBYTE, 3, "VEC3", 0, true);
    w.doc["accessors"][pos2]["min"] = {0, 0, 0};
    w.doc["accessors"][pos2]["max"] = {1, 1, 0};
    const int nrm2 = w.accessor(w.view(bytes(snormals), 8), SHORT, 3, "VEC3", 0, true);
    const int uv2 = w.accessor(w.view(bytes(buvs)), BYTE, 3, "VEC2");
    const int shorts_mesh =
        w.mesh({{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}}}});
    const int bytes_mesh =
        w.mesh({{"attributes", {{"POSITION", pos2}, {"NORMAL", nrm2}, {"TEXCOORD_0", uv2}}}});
    w.node({{"mesh", shorts_mesh}, {"scale", {0.001, 0.001, 0.001}}});
    w.node({{"mesh", bytes_mesh}, {"translation", {5, 0, 0}}, {"scale", {2, 2, 2}}});
    w.scene({0, 1});
    const Model model = load(w);
    ASSERT_EQ(model.meshes.size(), 2u);
    const scene::MeshData& a = model.meshes[0];
    expect_near(a.vertices[1].position, {1000, 0, 0});
    expect_near(a.vertices[2].position, {0, 2000, 0});
    expect_near(a.vertices[0].normal, {0, 0, 1});
    EXPECT_TRUE(a.has_uv);
    EXPECT_FLOAT_EQ(a.vertices[1].uv.x, 1.0f);
    EXPECT_FLOAT_EQ(a.vertices[2].uv.y, 1.0f);
    const scene::MeshData& b = model.meshes[1];
    expect_near(b.vertices[1].position, {1, 0, 0});
    expect_near(b.vertices[2].normal, {0, 1, 0});
    EXPECT_FLOAT_EQ(b.vertices[1].uv.x, 3.0f);
    EXPECT_FLOAT_EQ(b.vertices[2].uv.y, -2.0f);
    // The node scales do the dequantization: world bounds in metres.
    expect_near(model.bounds_min, {0, 0, 0});
    expect_near(model.bounds_max, {7, 2, 0});
}

} // namespace
