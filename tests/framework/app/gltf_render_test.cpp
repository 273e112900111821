// glTF files through the whole App on lavapipe with validation: files that must draw the same
// image as a reference file (issue 13: mirrored nodes, KHR_mesh_quantization).
#include <ink/app/app.hpp>
#include <ink/app/level.hpp>
#include <ink/gpu/readback.hpp>
#include <ink/gpu/vulkan/context.hpp>
#include <ink/render/procedural.hpp>
#include <ink/scene/hierarchy.hpp>
#include <ink/styles/builtin.hpp>
#include <ink/test/gltf_writer.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <vector>

namespace {

using namespace ink;
using namespace ink::assets::fixtures;
using nlohmann::json;

class GltfRender : public ::testing::Test {
  protected:
    void SetUp() override {
        m_before = gpu::Context::process_validation_counts().total();
        app::AppOptions options;
        options.size = {160, 120};
        options.validate = true;
        options.pipeline_cache = "none";
        auto created = app::App::create(options);
        if (!created) {
            GTEST_SKIP() << created.error().message;
        }
        m_app = std::move(*created);
        m_app->add_plugin(styles::BuiltinStyles{});
    }
    void TearDown() override {
        m_app.reset();
        EXPECT_EQ(gpu::Context::process_validation_counts().total(), m_before);
    }

    // A UV sphere (symmetric in x) drawn by one node; `quantized`: SHORT positions scaled back
    // by the node, normalized BYTE normals (KHR_mesh_quantization, as gltfpack writes them).
    std::filesystem::path sphere_file(const std::string& name, json node, bool quantized = false) {
        const scene::MeshData sphere = render::make_sphere(1.0f, 32, 16);
        GltfWriter w;
        json attributes;
        if (!quantized) {
            std::vector<glm::vec3> positions;
            std::vector<glm::vec3> normals;
            for (const scene::Vertex& v : sphere.vertices) {
                positions.push_back(v.position);
                normals.push_back(v.normal);
            }
            attributes = {{"POSITION", w.positions(positions)}, {"NORMAL", w.normals(normals)}};
        } else {
            constexpr float STEP = 1.0f / 16384.0f; // position units per metre: 16384
            std::vector<std::uint8_t> positions;
            std::vector<std::uint8_t> normals;
            for (const scene::Vertex& v : sphere.vertices) {
                for (int c = 0; c < 4; ++c) {
                    const float p = c < 3 ? v.position[c] / STEP : 0.0f;
                    const auto q = static_cast<std::int16_t>(std::lround(p));
                    positions.push_back(static_cast<std::uint8_t>(q & 0xff));
                    positions.push_back(static_cast<std::uint8_t>((q >> 8) & 0xff));
                    const float n = c < 3 ? v.normal[c] * 127.0f : 0.0f;
                    normals.push_back(
                        static_cast<std::uint8_t>(static_cast<std::int8_t>(std::lround(n))));
                }
            }
            const int pos = w.accessor(w.view(positions, 8), SHORT, sphere.vertices.size(), "VEC3");
            w.doc["accessors"][pos]["min"] = {-16384, -16384, -16384};
            w.doc["accessors"][pos]["max"] = {16384, 16384, 16384};
            const int nrm =
                w.accessor(w.view(normals, 4), BYTE, sphere.vertices.size(), "VEC3", 0, true);
            attributes = {{"POSITION", pos}, {"NORMAL", nrm}};
            w.doc["extensionsUsed"] = {"KHR_mesh_quantization"};
            w.doc["extensionsRequired"] = {"KHR_mesh_quantization"};
            node["scale"] = {STEP, STEP, STEP};
        }
        node["mesh"] = w.mesh({{"attributes", attributes}, {"indices", w.indices(sphere.indices)}});
        w.node(node);
        w.scene({0});
        return w.write_glb(m_dir.path(), name);
    }

    // Loads the file alone (the previous one's entities are gone) and renders two frames.
    gpu::HostImage render(const std::filesystem::path& path) {
        auto info = app::load_model(*m_app, path);
        EXPECT_TRUE(info) << (info ? "" : info.error().message);
        EXPECT_TRUE(m_app->prepare()); // this file's keys (a mirrored node: clockwise fronts)
        EXPECT_TRUE(m_app->run(2));
        auto image = gpu::read_image(m_app->device(), m_app->renderer().targets().color);
        EXPECT_TRUE(image);
        for (ecs::Entity e : info ? info->entities : std::vector<ecs::Entity>{}) {
            if (m_app->world().valid(e)) {
                scene::destroy_recursive(m_app->world(), e);
            }
        }
        return image ? *image : gpu::HostImage{};
    }

    // The same picture: under 0.5% of pixels off by more than 8/255, mean difference < 0.5.
    static void expect_same_image(const gpu::HostImage& a, const gpu::HostImage& b) {
        ASSERT_EQ(a.bytes.size(), b.bytes.size());
        std::size_t covered = 0;
        std::size_t differ = 0;
        double sum = 0.0;
        for (std::size_t i = 0; i < a.bytes.size(); i += 4) {
            int worst = 0;
            for (std::size_t c = 0; c < 3; ++c) {
                worst = std::max(worst, std::abs(int(a.bytes[i + c]) - int(b.bytes[i + c])));
            }
            sum += worst;
            differ += worst > 8 ? 1 : 0;
            covered += a.bytes[i] < 250 ? 1 : 0; // the sphere, not the paper-white background
        }
        const std::size_t pixels = a.bytes.size() / 4;
        ASSERT_GT(covered, pixels / 10) << "the sphere covers the frame";
        EXPECT_LT(differ, pixels / 200) << "pixels off by more than 8/255";
        EXPECT_LT(sum / static_cast<double>(pixels), 0.5) << "mean difference per pixel";
    }

    std::unique_ptr<app::App> m_app;
    std::uint32_t m_before = 0;
    TempDir m_dir;
};

// Issue 13: a node scaled by (-1, 1, 1) over a mesh symmetric in x draws the unmirrored image
// (the loader once reversed the winding and the key flipped the front face too: the far inside
// faces were drawn, shaded dark where lit).
TEST_F(GltfRender, MirroredNodeLooksLikeTheUnmirroredOne) {
    const gpu::HostImage plain = render(sphere_file("plain", {{"name", "plain"}}));
    const gpu::HostImage mirrored =
        render(sphere_file("mirrored", {{"name", "mirrored"}, {"scale", {-1, 1, 1}}}));
    expect_same_image(plain, mirrored);
}

// Issue 13: KHR_mesh_quantization (SHORT positions, BYTE normals, the node's scale dequantizing)
// draws what the float file draws.
TEST_F(GltfRender, QuantizedMeshLooksLikeTheFloatOne) {
    const gpu::HostImage plain = render(sphere_file("float", {{"name", "float"}}));
    const gpu::HostImage quantized = render(sphere_file("quantized", {{"name", "q"}}, true));
    expect_same_image(plain, quantized);
}

} // namespace
