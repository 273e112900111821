#include "cel_harness.hpp"

#include <ink/ecs/world.hpp>
#include <ink/styles/builtin.hpp>
#include <ink/tools/image_file.hpp>

#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace ink::test {

glm::u8vec4 SceneFrame::rgba(std::uint32_t x, std::uint32_t y) const {
    const std::uint8_t* p = &color.bytes[(std::size_t{y} * color.width + x) * 4];
    return {p[0], p[1], p[2], p[3]};
}

glm::vec4 SceneFrame::color_at(std::uint32_t x, std::uint32_t y) const {
    if (color.format == gpu::Format::RGBA16Float) {
        std::uint16_t h[4];
        std::memcpy(h, &color.bytes[(std::size_t{y} * color.width + x) * 8], 8);
        return {glm::unpackHalf1x16(h[0]), glm::unpackHalf1x16(h[1]), glm::unpackHalf1x16(h[2]),
                glm::unpackHalf1x16(h[3])};
    }
    return glm::vec4(rgba(x, y)) / 255.0f;
}

std::uint32_t SceneFrame::object(std::uint32_t x, std::uint32_t y) const {
    return render::id_target_object(
        render::geometry_texel(geometry.bytes.data(), std::size_t{y} * geometry.width + x).id);
}

glm::vec3 SceneFrame::view_normal(std::uint32_t x, std::uint32_t y) const {
    return render::geometry_texel(geometry.bytes.data(), std::size_t{y} * geometry.width + x)
        .normal;
}

void CelRenderTest::SetUp() {
    GpuTest::SetUp();
    if (IsSkipped()) {
        return;
    }
    ASSERT_TRUE(styles::add_builtin_styles(m_styles));
    render::SceneTargets targets;
    targets.color = color_format();
    m_styles.set_targets(targets);
    m_renderer = std::make_unique<render::Renderer>(device(), m_styles);
}

void CelRenderTest::TearDown() {
    m_renderer.reset();
    GpuTest::TearDown();
}

SceneFrame CelRenderTest::render(const render::DrawList& draws, const render::RenderView& view,
                                 std::span<const render::GpuLight> lights, gpu::Extent extent) {
    SceneFrame frame;
    render::FrameScene scene;
    scene.draws = draws;
    scene.view = view;
    scene.lights.assign(lights.begin(), lights.end());
    scene.extra_targets = render::TARGET_NORMAL | render::TARGET_ID;
    std::vector<render::PipelineKey> keys;
    for (const render::DrawItem& item : draws.items) {
        render::PipelineKey k = item.key;
        k.targets = scene.extra_targets;
        keys.push_back(k);
    }
    auto warm = m_styles.prewarm(device(), keys);
    EXPECT_TRUE(warm) << (warm ? "" : warm.error().message);
    if (!warm) {
        return frame;
    }
    // Load time as the App does it: the styles' frame textures (hatching's TAMs).
    auto prepared = m_renderer->prepare(gpu::Format::RGBA8Unorm);
    EXPECT_TRUE(prepared) << (prepared ? "" : prepared.error().message);
    if (!prepared) {
        return frame;
    }
    auto planned = m_renderer->plan_frame(scene);
    EXPECT_TRUE(planned) << (planned ? "" : planned.error().message);
    if (!planned) {
        return frame;
    }
    auto output = device().create_image(
        {extent.width, extent.height, 1, 1, gpu::Format::RGBA8Unorm,
         gpu::IMAGE_COLOR_ATTACHMENT | gpu::IMAGE_SAMPLED | gpu::IMAGE_TRANSFER_SRC,
         "test output"});
    EXPECT_TRUE(output);
    if (!output) {
        return frame;
    }
    auto cmd = device().begin_frame();
    EXPECT_TRUE(cmd);
    if (!cmd) {
        return frame;
    }
    auto recorded = m_renderer->record(**cmd, scene, *output);
    EXPECT_TRUE(recorded) << (recorded ? "" : recorded.error().message);
    if (!recorded) {
        device().abandon_frame();
        return frame;
    }
    EXPECT_TRUE(device().submit_frame());
    device().wait_idle();
    const render::SceneTargetImages& t = m_renderer->targets();
    auto color = gpu::read_image(device(), t.color);
    auto geometry = gpu::read_image(device(), t.geometry);
    EXPECT_TRUE(color && geometry);
    if (color && geometry) {
        frame.color = std::move(*color);
        frame.geometry = std::move(*geometry);
    }
    device().destroy(*output);
    return frame;
}

void CelRenderTest::add_draw(render::DrawList& draws, const CelLook& look, MeshHandle mesh,
                             MaterialHandle material, std::uint32_t object_id, glm::vec4 base_color,
                             const glm::mat4& model, std::uint32_t flags, std::uint8_t key_flags) {
    add_styled_draw(
        draws, look.style,
        [&look](ecs::World& world, ecs::Entity e) {
            world.emplace<styles::CelParams>(e, look.params);
        },
        mesh, material, object_id, base_color, model, flags, key_flags);
}

void CelRenderTest::add_styled_draw(render::DrawList& draws, const std::string& style_name,
                                    const std::function<void(ecs::World&, ecs::Entity)>& params,
                                    MeshHandle mesh, MaterialHandle material,
                                    std::uint32_t object_id, glm::vec4 base_color,
                                    const glm::mat4& model, std::uint32_t flags,
                                    std::uint8_t key_flags) {
    const auto style = m_styles.id_named(style_name);
    ASSERT_TRUE(style) << style_name;
    const render::StyleProgram& program = *m_styles.find(*style);
    ecs::World world;
    const ecs::Entity e = world.create();
    params(world, e);
    render::ObjectData object;
    object.model = model;
    object.normal_matrix = glm::transpose(glm::inverse(model));
    object.base_color = base_color;
    program.write_object(world, e, object.style);
    object.ids = {object_id, flags, 0u, 0u};
    render::DrawItem item;
    item.key.style = *style;
    item.key.style_bits = program.key_bits(world, e);
    item.key.flags = key_flags;
    item.mesh = mesh;
    item.material = material;
    item.object = draws.add_object(object);
    draws.items.push_back(item);
}

render::GpuLight ambient_only_light(float ambient) {
    render::GpuLight l;
    l.position = glm::vec4(0.0f); // w = 0: directional, so DFO = 1
    l.direction = glm::vec4(0.0f, 0.0f, -1.0f, 0.0f);
    l.diffuse = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    l.specular = glm::vec4(0.0f);
    l.ambient = glm::vec4(glm::vec3(ambient), 1.0f);
    return l;
}

void save_test_image(const gpu::HostImage& image, const std::string& name) {
    const char* dir = std::getenv("INK_TEST_IMAGES");
    if (dir == nullptr || *dir == '\0' || image.bytes.empty()) {
        return;
    }
    std::filesystem::create_directories(dir);
    auto written =
        tools::write_image_file(std::filesystem::path(dir) / (name + ".png"), to_rgba8(image));
    EXPECT_TRUE(written) << (written ? "" : written.error().message);
}

HueChroma hue_chroma(glm::vec3 c) {
    const float mx = std::max({c.r, c.g, c.b});
    const float mn = std::min({c.r, c.g, c.b});
    HueChroma out;
    out.chroma = mx - mn;
    if (out.chroma <= 0.0f) {
        return out;
    }
    float h = 0.0f;
    if (mx == c.r) {
        h = (c.g - c.b) / out.chroma;
        h = h < 0.0f ? h + 6.0f : h;
    } else if (mx == c.g) {
        h = (c.b - c.r) / out.chroma + 2.0f;
    } else {
        h = (c.r - c.g) / out.chroma + 4.0f;
    }
    out.hue = 60.0f * h;
    return out;
}

gpu::HostImage to_rgba8(const gpu::HostImage& image) {
    if (image.format != gpu::Format::RGBA16Float) {
        return image;
    }
    gpu::HostImage out{image.width, image.height, gpu::Format::RGBA8Unorm, {}};
    out.bytes.resize(std::size_t{image.width} * image.height * 4);
    for (std::size_t i = 0; i < out.bytes.size(); ++i) {
        std::uint16_t h = 0;
        std::memcpy(&h, &image.bytes[i * 2], 2);
        const float v = std::clamp(glm::unpackHalf1x16(h), 0.0f, 1.0f);
        out.bytes[i] = static_cast<std::uint8_t>(std::lround(v * 255.0f));
    }
    return out;
}

} // namespace ink::test
