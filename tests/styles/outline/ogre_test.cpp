// The paper's Figure 3 on the ogre head (../shared/corpus/models/ogrehead, the model of the
// paper's figures), on lavapipe with validation: Sobel on the colour image draws lines inside the
// texture, depth + normal edges do not. Measured by rendering the head textured and with the
// texture taken off (same geometry, same lighting): the colour method's lines change, the
// depth + normal lines stay exactly where they were. Skips when the corpus is absent.
#include "outline_harness.hpp"

#include <ink/app/level.hpp>
#include <ink/styles/outline.hpp>
#include <ink/test/gltf_corpus.hpp>

#include <cstring>

namespace {

using namespace ink;
using test::OutlineTest;

const glm::vec3 MAGENTA(1.0f, 0.0f, 1.0f);

// Pixels where `a` and `b` differ by more than 2 levels in some channel.
std::vector<bool> changed(const test::RgbaImage& a, const test::RgbaImage& b) {
    std::vector<bool> out(static_cast<std::size_t>(a.width) * a.height);
    for (std::size_t i = 0; i < out.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            out[i] = out[i] || std::abs(a.rgba[i * 4 + c] - b.rgba[i * 4 + c]) > 2;
        }
    }
    return out;
}

std::size_t count(const std::vector<bool>& v) {
    return static_cast<std::size_t>(std::count(v.begin(), v.end(), true));
}

// Pixels in `a` and not in `b`.
std::size_t only_in(const std::vector<bool>& a, const std::vector<bool>& b) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        n += a[i] && !b[i] ? 1 : 0;
    }
    return n;
}

TEST_F(OutlineTest, OgreHeadColourEdgesFindTheTextureAndDepthNormalEdgesDoNot) {
    const std::filesystem::path head = test::corpus_dir() / "models" / "ogrehead" / "ogrehead.glb";
    if (!std::filesystem::exists(head)) {
        GTEST_SKIP() << "corpus model not found: " << head;
    }
    if (!make_app({640, 640})) {
        GTEST_SKIP() << "no Vulkan device";
    }
    auto loaded = app::load_scene_file(*m_app, head);
    ASSERT_TRUE(loaded) << loaded.error().message;
    // The same materials without their textures, to tell texture lines from geometry lines.
    ecs::World& world = m_app->world();
    std::vector<std::pair<ecs::Entity, std::pair<MaterialHandle, MaterialHandle>>> materials;
    world.view<const scene::Renderable>().each([&](ecs::Entity e, const scene::Renderable& r) {
        auto flat = m_app->renderer().add_material(m_app->renderer().material(r.material).data);
        ASSERT_TRUE(flat);
        materials.push_back({e, {r.material, *flat}});
    });
    ASSERT_FALSE(materials.empty());
    styles::set_outlines(world, test::outline(scene::OutlineMethod::Edges, 2.0f, MAGENTA));
    prepare({std::nullopt, std::nullopt, 0.0f, 0.0f});

    std::size_t object = 0;
    std::vector<bool> lines[2][2]; // [colour method?][textured?]
    for (const bool textured : {true, false}) {
        for (auto& [e, m] : materials) {
            world.patch<scene::Renderable>(e).material = textured ? m.first : m.second;
        }
        const std::string tag = textured ? "textured" : "flat";
        world.view<scene::Outline>().each([](scene::Outline& o) { o.enabled = false; });
        const test::RgbaImage plain = frame("ogre-" + tag);
        world.view<scene::Outline>().each([](scene::Outline& o) { o.enabled = true; });
        for (const bool colour : {true, false}) {
            world.set_resource<styles::EdgeSettings>(styles::EdgeSettings{
                .method = colour ? styles::EdgeMethod::Colour : styles::EdgeMethod::DepthNormal});
            const test::RgbaImage edged =
                frame("ogre-" + tag + (colour ? "-colour" : "-depth-normal"));
            lines[colour ? 1 : 0][textured ? 1 : 0] = changed(edged, plain);
        }
        if (textured) {
            for (std::size_t i = 0; i < plain.rgba.size(); i += 4) {
                object += test::is_background(&plain.rgba[i]) ? 0 : 1;
            }
        }
    }
    ASSERT_GT(object, 20000u) << "the head fills the view";
    // Lines the texture adds (or takes away): present with it, absent without, or the reverse.
    const std::size_t colour_texture_lines =
        only_in(lines[1][1], lines[1][0]) + only_in(lines[1][0], lines[1][1]);
    const std::size_t depth_normal_texture_lines =
        only_in(lines[0][1], lines[0][0]) + only_in(lines[0][0], lines[0][1]);
    std::printf("ogre head, %zu object pixels: colour edges %zu line px (%zu from the texture), "
                "depth-normal edges %zu line px (%zu from the texture)\n",
                object, count(lines[1][1]), colour_texture_lines, count(lines[0][1]),
                depth_normal_texture_lines);
    EXPECT_GT(colour_texture_lines, object / 200) << "Sobel on colour draws the texture";
    EXPECT_GT(colour_texture_lines, count(lines[1][1]) / 5)
        << "a good part of the colour method's lines come from the texture";
    EXPECT_EQ(depth_normal_texture_lines, 0u) << "depth + normal lines follow the geometry only";
    EXPECT_GT(count(lines[0][1]), object / 50) << "depth + normal edges draw the head's lines";
}

} // namespace
