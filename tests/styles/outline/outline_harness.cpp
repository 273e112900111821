#include "outline_harness.hpp"

#include <ink/gpu/vulkan/context.hpp>
#include <ink/render/frame_scene.hpp>
#include <ink/styles/builtin.hpp>
#include <ink/tools/image_file.hpp>

#include <cstdlib>
#include <filesystem>

namespace ink::test {

scene::Outline outline(scene::OutlineMethod method, float width, glm::vec3 color,
                       scene::OutlineUnit unit) {
    scene::Outline o;
    o.method = method;
    o.width = width;
    o.color = color;
    o.unit = unit;
    return o;
}

bool is_color(const std::uint8_t* p, glm::vec3 c, int tolerance) {
    for (int i = 0; i < 3; ++i) {
        if (std::abs(static_cast<int>(p[i]) - static_cast<int>(c[i] * 255.0f + 0.5f)) > tolerance) {
            return false;
        }
    }
    return true;
}

bool is_background(const std::uint8_t* p) {
    return p[0] >= 252 && p[1] >= 252 && p[2] >= 252;
}

void OutlineTest::SetUp() {
    m_before = gpu::Context::process_validation_counts().total();
}

void OutlineTest::TearDown() {
    m_app.reset();
    EXPECT_EQ(gpu::Context::process_validation_counts().total(), m_before)
        << "validation layer reported warnings or errors (see log above)";
}

bool OutlineTest::make_app(gpu::Extent size) {
    m_app.reset();
    m_camera.reset();
    app::AppOptions options;
    options.size = size;
    options.validate = true;
    options.pipeline_cache = "none";
    auto created = app::App::create(options);
    if (!created) {
        return false;
    }
    m_app = std::move(*created);
    m_app->add_plugin(styles::BuiltinStyles{});
    return true;
}

ecs::Entity OutlineTest::spawn(const scene::MeshData& mesh, glm::vec3 at, glm::vec4 color,
                               const char* style, glm::vec3 scale) {
    auto handle = m_app->renderer().add_mesh(mesh);
    EXPECT_TRUE(handle);
    scene::MaterialData material;
    material.base_color = color;
    auto mat = m_app->renderer().add_material(material);
    EXPECT_TRUE(mat);
    ecs::World& w = m_app->world();
    const ecs::Entity e = w.create();
    w.emplace<scene::Transform>(e, scene::Transform{at, glm::quat(1, 0, 0, 0), scale});
    w.emplace<scene::WorldTransform>(e);
    w.emplace<scene::Renderable>(e, scene::Renderable{*handle, *mat, true});
    w.emplace<scene::Style>(e, scene::Style{*m_app->styles().id_named(style)});
    return e;
}

void OutlineTest::prepare(const render_tool::OrbitCamera& camera) {
    auto prepared = m_app->prepare();
    ASSERT_TRUE(prepared) << prepared.error().message;
    orbit(camera);
}

void OutlineTest::orbit(const render_tool::OrbitCamera& camera) {
    if (m_camera) {
        m_app->world().destroy(*m_camera);
    }
    m_camera = render_tool::place_orbit_camera(*m_app, camera);
}

RgbaImage OutlineTest::frame(const std::string& name) {
    RgbaImage img;
    m_app->offscreen()->request_readback();
    auto f = m_app->frame();
    EXPECT_TRUE(f) << (f ? "" : f.error().message);
    m_app->device().wait_idle();
    auto host = m_app->offscreen()->take_readback();
    EXPECT_TRUE(host.has_value()) << "readback did not complete";
    if (!host) {
        return img;
    }
    if (const char* dir = std::getenv("INK_TEST_IMAGES"); dir != nullptr && !name.empty()) {
        std::filesystem::create_directories(dir);
        (void)tools::write_image_file(std::filesystem::path(dir) / (name + ".png"), *host);
    }
    img.width = static_cast<int>(host->width);
    img.height = static_cast<int>(host->height);
    img.rgba = std::move(host->bytes);
    return img;
}

glm::mat4 OutlineTest::view_proj() const {
    const render::RenderView& v = m_app->world().resource<render::FrameScene>().view;
    return v.proj * v.view;
}

glm::vec2 OutlineTest::to_pixel(glm::vec3 world) const {
    const glm::vec4 clip = view_proj() * glm::vec4(world, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    const gpu::Extent e = m_app->presenter().extent();
    return {(ndc.x * 0.5f + 0.5f) * static_cast<float>(e.width),
            (ndc.y * 0.5f + 0.5f) * static_cast<float>(e.height)};
}

} // namespace ink::test
