// Pipelines specialised on the frame's light layout (issue 18): the layout's bits, the constants
// scene_pipeline_base derives from a key, the push constants of a draw; and on lavapipe with
// validation, a specialised pipeline draws the same image as the generic LIGHTS_ANY loop, which
// a frozen library falls back to when the lights change after the prewarm.
#include "render_fixture.hpp"

#include <ink/render/style_program.hpp>
#include <ink/render/style_system.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace {

using namespace ink;

render::GpuLight light_of(int type, glm::vec3 specular) {
    render::GpuLight l;
    l.position = {1.0f, 2.0f, 3.0f, static_cast<float>(type)};
    l.direction = {0.0f, -1.0f, 0.0f, 0.8f};
    l.diffuse = {0.8f, 0.8f, 0.8f, 100.0f};
    l.specular = {specular, 0.0f};
    l.ambient = {0.05f, 0.05f, 0.05f, 0.9f};
    return l;
}

std::optional<std::uint32_t> constant(const gpu::PipelineDesc& d, std::uint32_t id) {
    for (const auto& c : d.spec_constants) {
        if (c.id == id) {
            return c.value;
        }
    }
    return std::nullopt;
}

TEST(LightLayout, PacksCountTypesAndSpecular) {
    const render::GpuLight sun = light_of(0, glm::vec3(0.0f));
    EXPECT_EQ(render::light_layout(std::span(&sun, 1)), 2u) << "count 1 + 1, directional, no spec";
    const std::vector<render::GpuLight> mixed = {light_of(1, glm::vec3(0.0f)),
                                                 light_of(2, glm::vec3(0.0f)),
                                                 light_of(0, glm::vec3(0.0f, 0.3f, 0.0f))};
    const std::uint32_t layout = render::light_layout(mixed);
    EXPECT_EQ(layout & 0xfu, 4u);
    EXPECT_EQ((layout >> 4) & 0xffffu, 1u | (2u << 2) | (0u << 4));
    EXPECT_EQ((layout >> 20) & 1u, 1u) << "one light has a specular colour";
    EXPECT_TRUE(render::layout_has_specular(layout));
    EXPECT_EQ(render::layout_specular_lights(layout), 4u) << "light 2 alone";
    EXPECT_EQ(render::layout_specular_lights(render::light_layout(std::span(&sun, 1))), 0u);
    EXPECT_FALSE(render::layout_has_range(layout)) << "no light has a range";
    std::vector<render::GpuLight> ranged = mixed;
    ranged[1].specular.w = 6.0f;
    EXPECT_TRUE(render::layout_has_range(render::light_layout(ranged)));
    EXPECT_NE(render::light_layout({}), render::LIGHTS_ANY) << "no lights: count 0, not 'any'";
    const std::vector<render::GpuLight> many(12, light_of(1, glm::vec3(0.0f)));
    EXPECT_EQ(render::light_layout(many) & 0xfu, static_cast<std::uint32_t>(render::MAX_LIGHTS) + 1)
        << "at most MAX_LIGHTS, as the frame uploads";
}

TEST(LightLayout, KeysBecomeSpecialisationConstants) {
    render::PipelineKey key;
    gpu::PipelineDesc any = render::scene_pipeline_base(key, {});
    EXPECT_FALSE(constant(any, render::SPEC_LIGHT_COUNT)) << "LIGHTS_ANY: the loop";
    EXPECT_FALSE(constant(any, render::SPEC_TEXTURED));
    EXPECT_FALSE(constant(any, render::SPEC_UNLIT));
    const std::vector<render::GpuLight> lights = {light_of(2, glm::vec3(0.0f)),
                                                  light_of(1, glm::vec3(0.0f))};
    key.lights = render::light_layout(lights);
    key.flags = render::KEY_TEXTURED | render::KEY_UNLIT;
    const gpu::PipelineDesc d = render::scene_pipeline_base(key, {});
    EXPECT_EQ(constant(d, render::SPEC_LIGHT_COUNT), 2u);
    EXPECT_EQ(constant(d, render::SPEC_LIGHT_TYPES), 2u | (1u << 2));
    EXPECT_EQ(constant(d, render::SPEC_LIGHT_SPECULAR), 0u);
    EXPECT_EQ(constant(d, render::SPEC_LIGHT_RANGED), 0u);
    EXPECT_EQ(constant(d, render::SPEC_TEXTURED), 1u);
    EXPECT_EQ(constant(d, render::SPEC_UNLIT), 1u);
    const std::vector<render::GpuLight> shiny = {light_of(1, glm::vec3(0.5f)),
                                                 light_of(0, glm::vec3(0.0f)),
                                                 light_of(0, glm::vec3(0.0f, 0.0f, 0.1f))};
    key.lights = render::light_layout(shiny);
    EXPECT_EQ(constant(render::scene_pipeline_base(key, {}), render::SPEC_LIGHT_SPECULAR), 5u)
        << "lights 0 and 2 have specular colours, the sun between them none";
    std::vector<render::GpuLight> ranged = shiny;
    ranged[0].specular.w = 6.0f;
    key.lights = render::light_layout(ranged);
    EXPECT_EQ(constant(render::scene_pipeline_base(key, {}), render::SPEC_LIGHT_RANGED), 1u)
        << "a light with a range: its test stays";

    render::PipelineKey other = key;
    other.lights = render::LIGHTS_ANY;
    EXPECT_FALSE(other == key) << "keys differ by their light layout";
    EXPECT_NE(render::PipelineKeyHash{}(other), render::PipelineKeyHash{}(key));
    EXPECT_EQ(render::StyleLibrary::any_lights_fallback(key), other);
}

TEST(LightLayout, DrawConstantsCarryTheObjectsPerDrawFields) {
    render::ObjectData o;
    o.model[3] = glm::vec4(1.0f, 2.0f, 3.0f, 1.0f);
    o.base_color = {0.1f, 0.2f, 0.3f, 0.4f};
    o.emissive = {0.5f, 0.0f, 0.0f, 1.0f};
    o.uv_transform = {0.25f, 0.5f, 2.0f, 3.0f};
    const float cutoff = 0.3f;
    std::memcpy(&o.ids.z, &cutoff, sizeof(cutoff));
    o.style[0] = {4.0f, 0.12f, 7.0f, 0.0f};
    const render::DrawConstants c = render::draw_constants(o, 7);
    EXPECT_EQ(c.model, o.model);
    EXPECT_EQ(c.base_color, o.base_color);
    EXPECT_EQ(c.emissive, o.emissive);
    EXPECT_EQ(c.uv_transform, o.uv_transform);
    EXPECT_EQ(c.id, 8u) << "the id target's value: the index + 1, no tag";
    o.ids.w = render::with_id_tag(render::OUTLINE_EDGES, 5);
    EXPECT_EQ(render::draw_constants(o, 7).id, 8u | (5u << render::ID_OBJECT_BITS))
        << "and the object's tag above it";
    EXPECT_EQ(c.alpha_cutoff, cutoff);
    EXPECT_EQ(c.style, glm::vec2(4.0f, 0.12f)) << "the style's two most-read values";
}

TEST(LightLayout, KeyFlagsSayWhetherTheMaterialEmitsOrIsUnlit) {
    render::MaterialInfo material;
    const render::MeshInfo mesh;
    EXPECT_EQ(
        render::object_key_flags(material, mesh, glm::mat4(1.0f)).flags & render::KEY_EMISSIVE, 0)
        << "no emission: no glow computed";
    material.data.emissive = {0.0f, 0.2f, 0.0f};
    const render::PipelineKey glowing = render::object_key_flags(material, mesh, glm::mat4(1.0f));
    EXPECT_NE(glowing.flags & render::KEY_EMISSIVE, 0);
    EXPECT_EQ(glowing.flags & render::KEY_UNLIT, 0);
    material.data.unlit = true;
    EXPECT_NE(render::object_key_flags(material, mesh, glm::mat4(1.0f)).flags & render::KEY_UNLIT,
              0);
    // A negative emission is not a glow, but still not zero: pipelines without the flag read
    // the emission as zero (render::surface_varyings).
    material.data.emissive = {-0.1f, 0.0f, 0.0f};
    EXPECT_NE(
        render::object_key_flags(material, mesh, glm::mat4(1.0f)).flags & render::KEY_EMISSIVE, 0);
}

class LightLayoutGpu : public test::RenderTest {
  protected:
    // Lights the frame with `lights`, keys the torus's draw on their layout and prewarms (then
    // freezes) its pipeline, so a frame that needs another one counts a fallback.
    ::testing::AssertionResult prewarm_for(std::vector<render::GpuLight> lights) {
        m_frame.lights = std::move(lights);
        render::PipelineKey key = m_frame.draws.items[0].key;
        key.lights = render::light_layout(m_frame.lights);
        m_frame.draws.items[0].key = key;
        m_styles.unfreeze();
        auto warm = m_styles.prewarm(device(), std::span(&key, 1));
        m_styles.freeze();
        if (!warm) {
            return ::testing::AssertionFailure() << "prewarm: " << warm.error().message;
        }
        return ::testing::AssertionSuccess();
    }

    // Draws the torus lit by `lights` with the pipeline specialised on their layout, then with
    // the LIGHTS_ANY loop (a frozen library falls back to it once a black point light changes
    // the layout), and expects the same image; the loop really ran (a fallback was counted).
    void expect_specialised_matches_loop(std::vector<render::GpuLight> lights) {
        gpu::OffscreenPresenter presenter(device(), {160, 90});
        ASSERT_TRUE(prewarm_for(std::move(lights)));
        const std::uint64_t fallbacks = m_styles.fallbacks();
        const auto special = frame(presenter, nullptr, true);
        ASSERT_TRUE(special);
        EXPECT_EQ(m_styles.fallbacks(), fallbacks);

        render::GpuLight black = light_of(1, glm::vec3(0.0f));
        black.diffuse = glm::vec4(0.0f, 0.0f, 0.0f, 100.0f);
        black.ambient = glm::vec4(0.0f);
        m_frame.lights.push_back(black);
        m_frame.draws.items[0].key.lights = render::light_layout(m_frame.lights);
        const auto generic = frame(presenter, nullptr, true);
        ASSERT_TRUE(generic);
        EXPECT_GT(m_styles.fallbacks(), fallbacks)
            << "the new layout was not prewarmed: the loop drew";

        ASSERT_EQ(special->bytes.size(), generic->bytes.size());
        int worst = 0;
        std::size_t lit = 0;
        for (std::size_t i = 0; i < special->bytes.size(); ++i) {
            worst = std::max(worst, std::abs(int(special->bytes[i]) - int(generic->bytes[i])));
            lit += special->bytes[i] > 40 ? 1 : 0;
        }
        EXPECT_LE(worst, 1) << "the same lighting, unrolled or looped";
        EXPECT_GT(lit, 1000u) << "the torus is drawn and lit";
    }

    // The torus lit by `lights`, drawn with the pipeline specialised on their layout.
    std::optional<gpu::HostImage> draw_lit(std::vector<render::GpuLight> lights) {
        gpu::OffscreenPresenter presenter(device(), {160, 90});
        EXPECT_TRUE(prewarm_for(std::move(lights)));
        auto image = frame(presenter, nullptr, true);
        EXPECT_TRUE(image) << "the frame failed";
        return image;
    }

    render::GpuLight spot() const {
        render::GpuLight l = light_of(2, glm::vec3(0.4f));
        l.position = {0.0f, 3.0f, 2.0f, 2.0f};
        l.direction = {0.0f, -0.8f, -0.6f, 0.7f};
        return l;
    }

    render::GpuLight sun(glm::vec3 specular) const {
        render::GpuLight l = light_of(0, specular);
        l.direction = {0.3f, -0.5f, -0.8f, 0.0f};
        return l;
    }
};

// Three lights of three types with specular.
TEST_F(LightLayoutGpu, SpecialisedPipelineDrawsWhatTheGenericLoopDraws) {
    expect_specialised_matches_loop({m_light, spot(), sun(glm::vec3(0.0f))});
}

// A spot light first, then a point light with a range and specular, then a sun.
TEST_F(LightLayoutGpu, SpotThenPointWithRangeThenSunDrawWhatTheLoopDraws) {
    render::GpuLight point = light_of(1, glm::vec3(0.2f));
    point.specular.w = 6.0f;
    expect_specialised_matches_loop({spot(), point, sun(glm::vec3(0.0f))});
}

// Other layouts: each light type alone and in pairs, with and without specular.
TEST_F(LightLayoutGpu, SpotWithSpecularDrawsWhatTheLoopDraws) {
    expect_specialised_matches_loop({spot()});
}

TEST_F(LightLayoutGpu, PointWithRangeAndSunDrawWhatTheLoopDraws) {
    render::GpuLight point = light_of(1, glm::vec3(0.0f));
    point.specular.w = 6.0f; // a range that cuts part of the torus off
    expect_specialised_matches_loop({point, sun(glm::vec3(0.0f))});
}

// Suns without specular: the specialised pipeline declares none of the optional varyings
// (mesh.vert.v0.spv), the loop all of them.
TEST_F(LightLayoutGpu, SunWithoutSpecularDrawsWhatTheLoopDraws) {
    expect_specialised_matches_loop({sun(glm::vec3(0.0f))});
}

TEST_F(LightLayoutGpu, TwoSunsWithoutSpecularDrawWhatTheLoopDraws) {
    render::GpuLight low = sun(glm::vec3(0.0f));
    low.direction = {-0.6f, -0.2f, -0.7f, 0.0f};
    low.diffuse = {0.2f, 0.3f, 0.6f, 0.0f};
    expect_specialised_matches_loop({sun(glm::vec3(0.0f)), low});
}

// The demo level's layout: a point light with specular, then a fill sun without, whose
// reflection and power the specialised pipeline leaves out.
TEST_F(LightLayoutGpu, PointWithSpecularThenPlainSunDrawWhatTheLoopDraws) {
    render::GpuLight point = light_of(1, glm::vec3(0.6f));
    point.position = {-1.0f, 2.0f, 3.0f, 1.0f};
    render::GpuLight fill = sun(glm::vec3(0.0f));
    fill.diffuse = {0.2f, 0.2f, 0.3f, 0.0f};
    expect_specialised_matches_loop({point, fill});
}

TEST_F(LightLayoutGpu, TwoSunsWithSpecularDrawWhatTheLoopDraws) {
    render::GpuLight low = sun(glm::vec3(0.5f, 0.4f, 0.3f));
    low.direction = {-0.6f, -0.2f, -0.7f, 0.0f};
    low.ambient = {0.1f, 0.0f, 0.05f, 0.0f};
    expect_specialised_matches_loop({sun(glm::vec3(0.3f)), low});
}

// The renderer makes light directions unit length (render::unit_light_direction) and the
// shaders use them as they are: a sun and a spot light whose directions are 4 and 1/4 times
// as long draw the very same image (the scaling is exact in floating point).
TEST_F(LightLayoutGpu, LightDirectionsOfAnyLengthDrawTheSameImage) {
    const render::GpuLight sun_light = sun(glm::vec3(0.3f));
    const render::GpuLight spot_light = spot();
    const auto unit = draw_lit({sun_light, spot_light});
    render::GpuLight long_sun = sun_light;
    long_sun.direction = glm::vec4(glm::vec3(sun_light.direction) * 4.0f, sun_light.direction.w);
    render::GpuLight short_spot = spot_light;
    short_spot.direction =
        glm::vec4(glm::vec3(spot_light.direction) * 0.25f, spot_light.direction.w);
    const auto scaled = draw_lit({long_sun, short_spot});
    ASSERT_TRUE(unit && scaled);
    ASSERT_EQ(unit->bytes.size(), scaled->bytes.size());
    std::size_t differ = 0;
    std::size_t lit = 0;
    for (std::size_t i = 0; i < unit->bytes.size(); ++i) {
        differ += unit->bytes[i] != scaled->bytes[i] ? 1 : 0;
        lit += unit->bytes[i] > 40 ? 1 : 0;
    }
    EXPECT_EQ(differ, 0u) << "bytes that changed with the directions' length";
    EXPECT_GT(lit, 1000u) << "the torus is drawn and lit";
}

TEST(LightDirection, IsMadeUnitLengthAsTheShadersDidAndKeepsW) {
    const glm::vec4 d(0.6f, -0.4f, -0.5f, 0.25f);
    const glm::vec4 u = render::unit_light_direction(d);
    const float length = std::sqrt((d.x * d.x + d.y * d.y) + d.z * d.z);
    EXPECT_EQ(u.x, d.x / length);
    EXPECT_EQ(u.y, d.y / length);
    EXPECT_EQ(u.z, d.z / length);
    EXPECT_EQ(u.w, 0.25f);
    EXPECT_NEAR(glm::length(glm::vec3(u)), 1.0f, 1e-6f);
    const glm::vec4 zero(0.0f, 0.0f, 0.0f, 0.5f);
    EXPECT_EQ(render::unit_light_direction(zero), zero) << "a zero direction stays zero, no NaN";
}

} // namespace
