// Outlines per object, on lavapipe with validation: edges are masked through the id target (an
// object without edges gets no line pixel, a boundary is drawn on the side of the object that
// asks for it), each object has its own colour and width, and the passes run, and the normal
// and id targets exist, only when some visible object asks for them.
#include "outline_harness.hpp"

#include <ink/render/frame_scene.hpp>
#include <ink/render/procedural.hpp>
#include <ink/styles/outline.hpp>

#include <algorithm>
#include <cstring>

namespace {

using namespace ink;
using test::OutlineTest;

const glm::vec3 MAGENTA(1.0f, 0.0f, 1.0f);
const glm::vec3 GREEN(0.0f, 1.0f, 0.0f);

bool differs(const test::RgbaImage& a, const test::RgbaImage& b, int x, int y) {
    return std::memcmp(a.at(x, y), b.at(x, y), 3) != 0;
}

class MaskTest : public OutlineTest {
  protected:
    // A sphere and, in front of it and overlapping it on screen, a cube.
    void make_scene() {
        if (!make_app({480, 320})) {
            GTEST_SKIP() << "no Vulkan device";
        }
        m_sphere = spawn(render::make_sphere(1.0f), glm::vec3(-0.6f, 0.0f, 0.0f),
                         {0.3f, 0.5f, 0.8f, 1.0f});
        m_cube =
            spawn(render::make_cube(0.6f), glm::vec3(0.6f, -0.2f, 1.2f), {0.85f, 0.6f, 0.2f, 1.0f});
        prepare({7.0f, 40.0f, 0.0f, 10.0f});
        m_plain = frame("mask-none");
    }

    // The entity drawn at each pixel of the last frame (its entity index + 1; 0 background).
    std::vector<std::uint32_t> entity_ids() {
        auto ids = gpu::read_image(m_app->device(), m_app->renderer().targets().geometry);
        EXPECT_TRUE(ids);
        const auto& objects = m_app->world().resource<render::FrameScene>().draws.objects;
        std::vector<std::uint32_t> out(std::size_t{ids->width} * ids->height);
        for (std::size_t i = 0; i < out.size(); ++i) {
            const std::uint32_t v = render::geometry_texel(ids->bytes.data(), i).id;
            const std::uint32_t object = render::id_target_object(v);
            out[i] = object == 0 ? 0u : objects[object - 1].ids.x;
        }
        return out;
    }

    bool running(const char* pass) const {
        const std::vector<std::string> names = m_app->renderer().pass_names();
        const auto it = std::find(names.begin(), names.end(), pass);
        EXPECT_NE(it, names.end()) << pass;
        return m_app->world()
            .resource<render::FrameScene>()
            .plan.active[static_cast<std::size_t>(it - names.begin())];
    }

    ecs::Entity m_sphere;
    ecs::Entity m_cube;
    test::RgbaImage m_plain;
};

TEST_F(MaskTest, AnObjectWithoutEdgesGetsNoLinePixels) {
    make_scene();
    if (IsSkipped()) {
        return;
    }
    m_app->world().emplace<scene::Outline>(
        m_sphere, test::outline(scene::OutlineMethod::Edges, 3.0f, MAGENTA));
    const test::RgbaImage edged = frame("mask-sphere-edges");
    const std::vector<std::uint32_t> ids = entity_ids();
    const std::uint32_t sphere = m_sphere.index() + 1;
    const std::uint32_t cube = m_cube.index() + 1;
    std::size_t on_cube = 0;
    std::size_t cube_pixels = 0;
    std::size_t on_sphere = 0;
    std::size_t boundary = 0; // sphere pixels next to the cube drawn as line
    for (int y = 1; y + 1 < edged.height; ++y) {
        for (int x = 1; x + 1 < edged.width; ++x) {
            const std::uint32_t id = ids[static_cast<std::size_t>(y) * edged.width + x];
            const bool changed = differs(edged, m_plain, x, y);
            if (id == cube) {
                ++cube_pixels;
                on_cube += changed ? 1 : 0;
            } else if (id == sphere && changed) {
                ++on_sphere;
                const std::uint32_t right = ids[static_cast<std::size_t>(y) * edged.width + x + 1];
                boundary += right == cube ? 1 : 0;
            }
        }
    }
    EXPECT_GT(cube_pixels, 2000u) << "the cube is in view";
    EXPECT_EQ(on_cube, 0u) << "the object without edges shows no line pixels";
    EXPECT_GT(on_sphere, 500u) << "the object with edges has its lines";
    EXPECT_GT(boundary, 20u) << "the sphere's side of the boundary with the cube is drawn";
}

TEST_F(MaskTest, EachObjectHasItsOwnMethodColourAndWidth) {
    make_scene();
    if (IsSkipped()) {
        return;
    }
    m_app->world().emplace<scene::Outline>(
        m_sphere, test::outline(scene::OutlineMethod::Edges, 2.0f, MAGENTA));
    m_app->world().emplace<scene::Outline>(m_cube,
                                           test::outline(scene::OutlineMethod::Hull, 4.0f, GREEN));
    const test::RgbaImage img = frame("mask-two-outlines");
    const std::vector<std::uint32_t> ids = entity_ids();
    const std::uint32_t cube = m_cube.index() + 1;
    std::size_t magenta_on_cube = 0;
    std::size_t green = 0;
    std::size_t magenta = 0;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            const std::uint8_t* p = img.at(x, y);
            const bool m = test::is_color(p, MAGENTA, 40);
            magenta += m ? 1 : 0;
            green += test::is_color(p, GREEN) ? 1 : 0;
            magenta_on_cube += m && ids[static_cast<std::size_t>(y) * img.width + x] == cube;
        }
    }
    EXPECT_GT(green, 400u) << "the cube's green hull";
    EXPECT_GT(magenta, 300u) << "the sphere's magenta edges";
    EXPECT_EQ(magenta_on_cube, 0u) << "the hull belongs to the cube: no edges on it";

    // Wider lines cover more pixels.
    m_app->world().patch<scene::Outline>(m_sphere).width = 6.0f;
    const test::RgbaImage wide = frame("mask-wide");
    std::size_t magenta_wide = 0;
    for (std::size_t i = 0; i < wide.rgba.size(); i += 4) {
        magenta_wide += test::is_color(&wide.rgba[i], MAGENTA, 40) ? 1 : 0;
    }
    EXPECT_GT(magenta_wide, magenta * 2);
}

TEST_F(MaskTest, PassesAndTargetsOnlyForWhatVisibleObjectsAskFor) {
    make_scene();
    if (IsSkipped()) {
        return;
    }
    const render::FramePlan& plan = m_app->world().resource<render::FrameScene>().plan;
    EXPECT_FALSE(running("hull"));
    EXPECT_FALSE(running("edges"));
    EXPECT_EQ(plan.scene_targets, 0u) << "no normal or id target without edges";
    EXPECT_FALSE(plan.depth_read);
    const bool direct_plain = plan.direct_output;

    m_app->world().emplace<scene::Outline>(m_cube,
                                           test::outline(scene::OutlineMethod::Hull, 2.0f, GREEN));
    frame();
    EXPECT_TRUE(running("hull"));
    EXPECT_FALSE(running("edges"));
    EXPECT_EQ(plan.scene_targets, 0u) << "the hull needs no normal or id target";
    EXPECT_TRUE(plan.depth_read) << "the hull is depth-tested against the scene";
    EXPECT_EQ(plan.direct_output, direct_plain)
        << "the hull draws over the scene colour without sampling it: no composite needed";

    m_app->world().patch<scene::Outline>(m_cube).method = scene::OutlineMethod::Both;
    const auto created = m_app->device().pipelines_created();
    frame();
    EXPECT_TRUE(running("hull"));
    EXPECT_TRUE(running("edges"));
    EXPECT_EQ(plan.scene_targets, render::TARGET_NORMAL | render::TARGET_ID);
    EXPECT_EQ(plan.direct_output, direct_plain) << "nor with edges";
    m_app->world().patch<scene::Outline>(m_cube).method = scene::OutlineMethod::Edges;
    frame();
    EXPECT_TRUE(running("edges"));
    EXPECT_EQ(plan.direct_output, direct_plain)
        << "depth + normal edges do not read the colour: the scene may still draw into the output";
    EXPECT_EQ(m_app->device().pipelines_created(), created)
        << "switching outlines at run time compiles nothing";

    // An object with edges out of view: nothing runs.
    m_app->world().patch<scene::Transform>(m_cube).translation = glm::vec3(0.0f, 500.0f, 0.0f);
    frame();
    EXPECT_FALSE(running("edges")) << "the outlined object is culled";
    EXPECT_FALSE(running("hull"));

    // And the edge method is a pass setting.
    m_app->world().patch<scene::Transform>(m_cube).translation = glm::vec3(0.6f, -0.2f, 1.2f);
    m_app->world().set_resource<styles::EdgeSettings>(
        styles::EdgeSettings{.method = styles::EdgeMethod::Colour});
    const test::RgbaImage colour = frame("mask-colour-edges");
    EXPECT_TRUE(running("edges"));
    EXPECT_FALSE(plan.direct_output) << "Sobel samples the scene colour";
    std::size_t changed = 0;
    for (int y = 0; y < colour.height; ++y) {
        for (int x = 0; x < colour.width; ++x) {
            changed += differs(colour, m_plain, x, y) ? 1 : 0;
        }
    }
    EXPECT_GT(changed, 500u) << "Sobel lines on the colour image";
    EXPECT_EQ(m_app->device().pipelines_created(), created) << "both methods were prewarmed";
}

} // namespace
