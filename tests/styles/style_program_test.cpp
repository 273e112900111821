// Tests of the built-in style programs' pipeline descriptions (no GPU): names, shaders,
// specialisation constants from the key, and how a Style fills the key and the ObjectData.
#include "cel/cel_style.hpp"

#include <ink/core/paths.hpp>
#include <ink/render/style_params.hpp>
#include <ink/scene/style_names.hpp>
#include <ink/styles/builtin.hpp>
#include <ink/styles/style_preset.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

namespace {

using namespace ink;
using scene::ShadingModel;

std::uint32_t constant(const gpu::PipelineDesc& d, std::uint32_t id) {
    for (const gpu::SpecConstant& c : d.spec_constants) {
        if (c.id == id) {
            return c.value;
        }
    }
    ADD_FAILURE() << d.name << " has no specialisation constant " << id;
    return UINT32_MAX;
}

class StylePrograms : public ::testing::Test {
  protected:
    void SetUp() override { styles::register_builtin_styles(m_library); }
    gpu::PipelineDesc specialize(ShadingModel model, std::uint8_t shades, std::uint8_t bands) {
        render::PipelineKey key;
        key.model = static_cast<std::uint8_t>(model);
        key.shades = shades;
        key.bands = bands;
        const render::StyleProgram* program = m_library.find(model);
        EXPECT_NE(program, nullptr);
        return program->specialize(key, m_library.targets());
    }
    render::StyleLibrary m_library;
};

TEST_F(StylePrograms, CelStylesAreRegisteredUnderTheirNames) {
    for (const char* name : {"plain", "cel-rgb", "cel-hsl", "cel-bands"}) {
        auto model = m_library.model_named(name);
        ASSERT_TRUE(model) << name;
        EXPECT_EQ(scene::shading_model_name(*model), name) << "preset names and styles agree";
    }
    EXPECT_EQ(m_library.model_named("cel-rgb"), ShadingModel::CelRgb);
    EXPECT_EQ(m_library.model_named("cel-hsl"), ShadingModel::CelHsl);
    EXPECT_EQ(m_library.model_named("cel-bands"), ShadingModel::CelBands);
}

TEST_F(StylePrograms, CelVariantsAreSpecialisationConstants) {
    const auto rgb = specialize(ShadingModel::CelRgb, 6, 0);
    EXPECT_EQ(rgb.fragment_shader, "cel.frag.spv");
    EXPECT_EQ(rgb.vertex_shader, "mesh.vert.spv");
    EXPECT_EQ(constant(rgb, styles::CEL_CONSTANT_MODE), 0u);
    EXPECT_EQ(constant(rgb, styles::CEL_CONSTANT_SHADES), 6u);
    const auto hsl = specialize(ShadingModel::CelHsl, 4, 0);
    EXPECT_EQ(hsl.fragment_shader, "cel.frag.spv");
    EXPECT_EQ(constant(hsl, styles::CEL_CONSTANT_MODE), 1u);
    EXPECT_EQ(constant(hsl, styles::CEL_CONSTANT_SHADES), 4u);
    const auto bands = specialize(ShadingModel::CelBands, 0, 4);
    EXPECT_EQ(constant(bands, styles::CEL_CONSTANT_MODE), 2u);
    EXPECT_EQ(constant(bands, styles::CEL_CONSTANT_BANDS), 4u);
    // Every variant is a different pipeline; the same key gives the same description.
    EXPECT_NE(gpu::hash(rgb), gpu::hash(hsl));
    EXPECT_NE(gpu::hash(specialize(ShadingModel::CelHsl, 3, 0)), gpu::hash(hsl));
    EXPECT_EQ(gpu::hash(specialize(ShadingModel::CelHsl, 4, 0)), gpu::hash(hsl));
    // The scene-pass state every style shares.
    EXPECT_EQ(hsl.color_count, 3u);
    EXPECT_EQ(hsl.depth_format, m_library.targets().depth);
}

TEST_F(StylePrograms, KeyDefaultsAndClamps) {
    EXPECT_EQ(constant(specialize(ShadingModel::CelRgb, 0, 0), styles::CEL_CONSTANT_SHADES), 4u);
    EXPECT_EQ(constant(specialize(ShadingModel::CelRgb, 200, 0), styles::CEL_CONSTANT_SHADES), 16u);
    EXPECT_EQ(constant(specialize(ShadingModel::CelBands, 0, 0), styles::CEL_CONSTANT_BANDS), 3u);
    EXPECT_EQ(constant(specialize(ShadingModel::CelBands, 0, 9), styles::CEL_CONSTANT_BANDS), 4u);
}

TEST_F(StylePrograms, CompiledShaderIsInTheShaderFolder) {
    EXPECT_TRUE(std::filesystem::exists(shader_dir() / "cel.frag.spv")) << shader_dir();
}

TEST(StyleParams, StyleSelectsOnlyTheKeyFieldsItsModelUses) {
    scene::Style s;
    s.shades = 6;
    s.bands = 2;
    s.model = ShadingModel::CelHsl;
    render::PipelineKey k = render::style_pipeline_key(s);
    EXPECT_EQ(k.shading(), ShadingModel::CelHsl);
    EXPECT_EQ(k.shades, 6);
    EXPECT_EQ(k.bands, 0);
    s.model = ShadingModel::CelBands;
    k = render::style_pipeline_key(s);
    EXPECT_EQ(k.shades, 0);
    EXPECT_EQ(k.bands, 2);
    s.model = ShadingModel::Plain;
    k = render::style_pipeline_key(s);
    EXPECT_EQ(k.bits(), render::PipelineKey{}.bits());
}

TEST(StyleParams, StyleFillsTheObjectData) {
    scene::Style s;
    s.shades = 5;
    s.dark_floor = 0.2f;
    s.bands = 4;
    s.thresholds = {0.1f, 0.2f, 0.3f, 1.0f};
    s.band_colors = {glm::vec3(0.1f), glm::vec3(0.2f, 0.3f, 0.4f), glm::vec3(0.5f),
                     glm::vec3(1.0f)};
    s.hatch_scale = 3.0f;
    render::ObjectData o;
    o.base_color = glm::vec4(0.5f);
    render::write_style_params(s, o);
    EXPECT_EQ(o.style, glm::vec4(5.0f, 0.2f, 4.0f, 3.0f));
    EXPECT_EQ(o.thresholds, glm::vec4(0.1f, 0.2f, 0.3f, 1.0f));
    EXPECT_EQ(o.band_colors[1], glm::vec4(0.2f, 0.3f, 0.4f, 1.0f));
    EXPECT_EQ(o.base_color, glm::vec4(0.5f)) << "other fields untouched";
}

} // namespace
