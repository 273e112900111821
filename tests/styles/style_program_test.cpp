// Tests of the built-in style programs (no GPU): names and ids, the pipeline descriptions their
// key bits specialise, the key bits and style data they take from CelParams, and the scene
// targets a key's target bits select.
#include "cel/cel_style.hpp"
#include "common/color_math.hpp"

#include <ink/core/paths.hpp>
#include <ink/ecs/world.hpp>
#include <ink/render/style_system.hpp>
#include <ink/styles/builtin.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <span>
#include <string>

namespace {

using namespace ink;
using styles::CelParams;

std::uint32_t constant(const gpu::PipelineDesc& d, std::uint32_t id) {
    for (const gpu::SpecConstant& c : d.spec_constants) {
        if (c.id == id) {
            return c.value;
        }
    }
    ADD_FAILURE() << d.name << " has no specialisation constant " << id;
    return UINT32_MAX;
}

bool has_constant(const gpu::PipelineDesc& d, std::uint32_t id) {
    for (const gpu::SpecConstant& c : d.spec_constants) {
        if (c.id == id) {
            return true;
        }
    }
    return false;
}

class StylePrograms : public ::testing::Test {
  protected:
    void SetUp() override { ASSERT_TRUE(styles::add_builtin_styles(m_library)); }
    scene::StyleId id(const char* name) {
        auto found = m_library.id_named(name);
        EXPECT_TRUE(found) << name;
        return found.value_or(0);
    }
    const render::StyleProgram& program(const char* name) { return *m_library.find(id(name)); }
    gpu::PipelineDesc specialize(const char* name, std::uint32_t bits) {
        render::PipelineKey key;
        key.style = id(name);
        key.style_bits = bits;
        return program(name).specialize(key, m_library.targets());
    }
    // Key bits and style data of an entity carrying `params` under style `name`.
    std::pair<std::uint32_t, render::StyleData> of(const char* name, const CelParams* params) {
        ecs::World world;
        const ecs::Entity e = world.create();
        if (params != nullptr) {
            world.emplace<CelParams>(e, *params);
        }
        render::StyleData data{};
        program(name).write_object(world, e, data);
        return {program(name).key_bits(world, e), data};
    }
    render::StyleLibrary m_library;
};

TEST_F(StylePrograms, BuiltinStylesAreRegisteredInOrderPlainFirst) {
    EXPECT_EQ(m_library.names(), (std::vector<std::string>{"plain", "cel-rgb", "cel-hsl",
                                                           "cel-bands", "hatch", "combined"}));
    EXPECT_EQ(id("plain"), scene::DEFAULT_STYLE) << "plain is the default style";
    EXPECT_FALSE(styles::add_builtin_styles(m_library)) << "a name registered twice is refused";
}

TEST_F(StylePrograms, CelVariantsAreSpecialisationConstants) {
    // A key of LIGHTS_ANY, untextured, not emitting: world position and v_draw (5).
    const auto rgb = specialize("cel-rgb", 6);
    EXPECT_EQ(rgb.fragment_shader, "cel.frag.v5.spv");
    EXPECT_EQ(rgb.vertex_shader, "mesh.vert.v5.spv");
    EXPECT_EQ(constant(rgb, styles::CEL_CONSTANT_MODE), 0u);
    EXPECT_EQ(constant(rgb, styles::CEL_CONSTANT_SHADES), 6u);
    const auto hsl = specialize("cel-hsl", 4);
    EXPECT_EQ(hsl.fragment_shader, "cel.frag.v5.spv");
    EXPECT_EQ(constant(hsl, styles::CEL_CONSTANT_MODE), 1u);
    EXPECT_EQ(constant(hsl, styles::CEL_CONSTANT_SHADES), 4u);
    const auto bands = specialize("cel-bands", 4);
    EXPECT_EQ(constant(bands, styles::CEL_CONSTANT_MODE), 2u);
    EXPECT_EQ(constant(bands, styles::CEL_CONSTANT_BANDS), 4u);
    // Every variant is a different pipeline; the same key gives the same description.
    EXPECT_NE(gpu::hash(rgb), gpu::hash(hsl));
    EXPECT_NE(gpu::hash(specialize("cel-hsl", 3)), gpu::hash(hsl));
    EXPECT_EQ(gpu::hash(specialize("cel-hsl", 4)), gpu::hash(hsl));
    EXPECT_EQ(hsl.depth_format, m_library.targets().depth);
}

// Styles that read the base colour only encoded have mesh.vert encode it, unless a texture
// multiplies the linear colour; cel-rgb and cel-hsl light the linear one.
TEST_F(StylePrograms, OnlyEncodedBaseReadersEncodeItPerVertex) {
    for (const char* name : {"cel-bands", "hatch"}) {
        EXPECT_EQ(constant(specialize(name, 3), render::SPEC_BASE_ENCODED), 1u) << name;
        render::PipelineKey textured;
        textured.style = id(name);
        textured.style_bits = 3;
        textured.flags = render::KEY_TEXTURED;
        EXPECT_FALSE(has_constant(program(name).specialize(textured, m_library.targets()),
                                  render::SPEC_BASE_ENCODED))
            << name << ", textured";
    }
    for (const char* name : {"plain", "cel-rgb", "cel-hsl", "combined"}) {
        EXPECT_FALSE(has_constant(specialize(name, 4), render::SPEC_BASE_ENCODED)) << name;
    }
}

// The scene pipelines leave the outline normal out of their vertex input (only the hull reads
// it), and the uv too unless the material is textured: lavapipe fetches every attribute a
// pipeline declares.
TEST_F(StylePrograms, ScenePipelinesFetchNoOutlineNormal) {
    EXPECT_EQ(specialize("plain", 0).vertex_layout, gpu::VertexLayout::MeshPositionNormal);
    EXPECT_EQ(specialize("cel-bands", 3).vertex_layout, gpu::VertexLayout::MeshPositionNormal);
    render::PipelineKey textured;
    textured.style = id("cel-bands");
    textured.flags = render::KEY_TEXTURED;
    EXPECT_EQ(program("cel-bands").specialize(textured, m_library.targets()).vertex_layout,
              gpu::VertexLayout::MeshSurface);
}

// The varyings a pipeline declares follow from its key (render::surface_varyings).
TEST_F(StylePrograms, SurfaceVaryingsAreWhatTheKeyReads) {
    using render::surface_varyings;
    const render::GpuLight sun{}; // position.w 0: directional, no specular colour
    render::GpuLight shiny = sun;
    shiny.specular = {0.5f, 0.5f, 0.5f, 0.0f};
    render::GpuLight point = sun;
    point.position.w = 1.0f;
    const render::GpuLight suns[] = {sun, sun};
    const render::GpuLight sun_point[] = {sun, point};
    render::PipelineKey key;
    EXPECT_EQ(surface_varyings(key, 0), render::VARYING_WORLD | render::VARYING_DRAW)
        << "a loop over any lights reads their count and positions";
    key.lights = render::light_layout(suns);
    EXPECT_EQ(surface_varyings(key, 0), 0u) << "suns without specular read no position";
    EXPECT_EQ(surface_varyings(key, render::VARYING_DRAW), render::VARYING_DRAW)
        << "what the style reads is kept";
    key.lights = render::light_layout(std::span(&shiny, 1));
    EXPECT_EQ(surface_varyings(key, 0), render::VARYING_WORLD) << "specular: the view direction";
    key.lights = render::light_layout(sun_point);
    EXPECT_EQ(surface_varyings(key, 0), render::VARYING_WORLD) << "a point light's distance";
    key.lights = render::light_layout(suns);
    key.targets = render::TARGET_GEOMETRY;
    EXPECT_EQ(surface_varyings(key, 0), render::VARYING_WORLD | render::VARYING_DRAW)
        << "the geometry target stores view depth and id";
    key.targets = 0;
    key.flags = render::KEY_TEXTURED | render::KEY_EMISSIVE;
    EXPECT_EQ(surface_varyings(key, 0), render::VARYING_UV | render::VARYING_EMISSIVE);
    EXPECT_EQ(render::surface_shader("plain.frag", render::VARYINGS_ALL), "plain.frag.spv");
    EXPECT_EQ(render::surface_shader("plain.frag", 5), "plain.frag.v5.spv");
}

// Both stages of a pipeline are built with the same varyings, and the build made every file a
// built-in style can pick (cmake's VARIED list against surface_varyings()).
TEST_F(StylePrograms, EveryVaryingSetABuiltinPicksWasBuilt) {
    const render::GpuLight sun{};
    render::GpuLight shiny = sun;
    shiny.specular = {0.5f, 0.5f, 0.5f, 0.0f};
    const std::uint32_t layouts[] = {render::LIGHTS_ANY, render::light_layout(std::span(&sun, 1)),
                                     render::light_layout(std::span(&shiny, 1))};
    const std::uint8_t flag_sets[] = {0, render::KEY_TEXTURED, render::KEY_EMISSIVE,
                                      render::KEY_TEXTURED | render::KEY_EMISSIVE};
    std::size_t lean = 0;
    for (const std::string& name : m_library.names()) {
        for (const std::uint32_t lights : layouts) {
            for (const std::uint8_t flags : flag_sets) {
                for (const std::uint8_t targets : {std::uint8_t{0}, render::TARGET_GEOMETRY}) {
                    render::PipelineKey key;
                    key.style = id(name.c_str());
                    key.lights = lights;
                    key.flags = flags;
                    key.targets = targets;
                    const gpu::PipelineDesc d =
                        program(name.c_str()).specialize(key, m_library.targets());
                    EXPECT_TRUE(std::filesystem::exists(shader_dir() / d.vertex_shader))
                        << name << ": " << d.vertex_shader;
                    EXPECT_TRUE(std::filesystem::exists(shader_dir() / d.fragment_shader))
                        << name << ": " << d.fragment_shader;
                    const auto suffix = [](const std::string& file) {
                        return file.substr(file.find('.', file.find('.') + 1));
                    };
                    EXPECT_EQ(suffix(d.vertex_shader), suffix(d.fragment_shader))
                        << name << ": " << d.vertex_shader << " with " << d.fragment_shader;
                    lean += d.vertex_shader == "mesh.vert.v0.spv" ? 1 : 0;
                }
            }
        }
    }
    EXPECT_GT(lean, 0u) << "plain under a sun declares none of the optional varyings";
}

TEST_F(StylePrograms, PlainUnderASunDeclaresNoOptionalVarying) {
    const render::GpuLight sun{};
    render::PipelineKey key;
    key.style = id("plain");
    key.lights = render::light_layout(std::span(&sun, 1));
    const gpu::PipelineDesc plain = program("plain").specialize(key, m_library.targets());
    EXPECT_EQ(plain.vertex_shader, "mesh.vert.v0.spv");
    EXPECT_EQ(plain.fragment_shader, "plain.frag.v0.spv");
    key.style = id("cel-hsl");
    const gpu::PipelineDesc cel = program("cel-hsl").specialize(key, m_library.targets());
    EXPECT_EQ(cel.vertex_shader, "mesh.vert.v0.spv") << "the dark floor comes in the alpha";
    EXPECT_EQ(cel.fragment_shader, "cel.frag.v0.spv");
}

// The cel models read only style[0].y of v_draw (cel-rgb and cel-hsl their dark floor,
// cel-bands its second threshold): opaque draws pass it in the base colour's alpha, which
// blended and alpha-tested draws need for themselves.
TEST_F(StylePrograms, OpaqueCelDrawsPassTheirStyleValueInTheBaseAlpha) {
    const render::GpuLight sun{};
    render::PipelineKey key;
    key.lights = render::light_layout(std::span(&sun, 1));
    key.style_bits = 4;
    for (const char* name : {"cel-rgb", "cel-hsl", "cel-bands"}) {
        key.style = id(name);
        key.flags = 0;
        const gpu::PipelineDesc opaque = program(name).specialize(key, m_library.targets());
        EXPECT_EQ(constant(opaque, render::SPEC_STYLE_IN_ALPHA), 1u) << name;
        EXPECT_EQ(opaque.vertex_shader, "mesh.vert.v0.spv") << name;
        for (const auto flag : {render::KEY_ALPHA_BLEND, render::KEY_ALPHA_MASK}) {
            key.flags = static_cast<std::uint8_t>(flag);
            const gpu::PipelineDesc d = program(name).specialize(key, m_library.targets());
            EXPECT_FALSE(has_constant(d, render::SPEC_STYLE_IN_ALPHA)) << name << " " << flag;
            EXPECT_EQ(d.vertex_shader, "mesh.vert.v4.spv") << name << " " << flag;
            EXPECT_EQ(d.fragment_shader, "cel.frag.v4.spv") << name << " " << flag;
        }
    }
    key.flags = 0;
    for (const char* name : {"plain", "hatch", "combined"}) {
        key.style = id(name);
        EXPECT_FALSE(has_constant(program(name).specialize(key, m_library.targets()),
                                  render::SPEC_STYLE_IN_ALPHA))
            << name;
    }
    EXPECT_TRUE(render::style_fits_alpha(render::PipelineKey{}));
    render::PipelineKey blended;
    blended.flags = static_cast<std::uint8_t>(render::KEY_ALPHA_BLEND | render::KEY_TEXTURED);
    EXPECT_FALSE(render::style_fits_alpha(blended));
}

TEST_F(StylePrograms, KeyBitsComeFromCelParamsAndOutOfRangeBitsAreClamped) {
    EXPECT_EQ(of("cel-rgb", nullptr).first, 4u) << "no CelParams: the default n_s";
    EXPECT_EQ(of("cel-bands", nullptr).first, 3u) << "no CelParams: the default band count";
    EXPECT_EQ(program("cel-hsl").default_bits(), 4u);
    EXPECT_EQ(program("plain").default_bits(), 0u);
    CelParams p;
    p.shades = 7;
    p.bands = 2;
    EXPECT_EQ(of("cel-rgb", &p).first, 7u);
    EXPECT_EQ(of("cel-hsl", &p).first, 7u);
    EXPECT_EQ(of("cel-bands", &p).first, 2u) << "cel-bands keys on bands, not shades";
    EXPECT_EQ(of("plain", &p).first, 0u) << "plain ignores cel parameters";
    p.shades = 200;
    EXPECT_EQ(of("cel-rgb", &p).first, 16u) << "values set in code are kept in range";
    EXPECT_EQ(constant(specialize("cel-rgb", 200), styles::CEL_CONSTANT_SHADES), 16u);
    EXPECT_EQ(constant(specialize("cel-bands", 9), styles::CEL_CONSTANT_BANDS), 4u);
}

TEST_F(StylePrograms, CelParamsFillTheStyleData) {
    CelParams p;
    p.shades = 5;
    p.dark_floor = 0.2f;
    p.bands = 4;
    p.thresholds = {0.1f, 0.2f, 0.3f, 1.0f};
    p.band_colors = {glm::vec3(0.1f), glm::vec3(0.2f, 0.3f, 0.4f), glm::vec3(0.5f),
                     glm::vec3(1.0f)};
    const render::StyleData d = of("cel-bands", &p).second;
    // cel.frag compares linear luminance: the thresholds decoded, 0.2 to 0.0331 (IEC 61966-2-1),
    // on the shaders' fit of the curve.
    const glm::vec4 linear = d[6];
    EXPECT_NEAR(linear.y, 0.0331048f, 1e-4f);
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(linear[i], styles::color::srgb_encode_fit_inverse(p.thresholds[i])) << i;
    }
    EXPECT_EQ(d[0], glm::vec4(linear.x, linear.y, 4.0f, 0.0f))
        << "cel-bands: its first two thresholds, decoded, where cel-rgb has shades and dark floor";
    EXPECT_EQ(of("cel-rgb", &p).second[0], glm::vec4(5.0f, 0.2f, 4.0f, 0.0f));
    EXPECT_EQ(d[1], glm::vec4(0.1f, 0.2f, 0.3f, 1.0f)) << "as given, for the C++ reference";
    EXPECT_EQ(d[3], glm::vec4(0.2f, 0.3f, 0.4f, 1.0f));
    EXPECT_EQ(of("cel-rgb", &p).second[6], linear) << "every cel model writes them";
    EXPECT_EQ(d[7], glm::vec4(0.0f)) << "data past the cel block is left alone";
    // The conversion is kept between objects: objects with other thresholds get their own.
    CelParams q = p;
    q.thresholds = {0.5f, 0.7f, 0.9f, 1.0f};
    const render::StyleData e = of("cel-bands", &q).second;
    EXPECT_EQ(e[6].x, styles::color::srgb_encode_fit_inverse(0.5f));
    EXPECT_NE(e[6], linear);
    EXPECT_EQ(of("cel-bands", &p).second[6], linear) << "and back";
    EXPECT_EQ(of("plain", &p).second[0], glm::vec4(0.0f)) << "plain writes no style data";
}

TEST_F(StylePrograms, TargetBitsSelectTheWrittenTargets) {
    render::PipelineKey key;
    const auto colour_only = render::scene_pipeline_base(key, m_library.targets());
    EXPECT_EQ(colour_only.color_count, 1u);
    EXPECT_FALSE(has_constant(colour_only, render::SPEC_WRITE_NORMAL));
    EXPECT_FALSE(has_constant(colour_only, render::SPEC_WRITE_ID));
    key.targets = render::TARGET_NORMAL | render::TARGET_ID;
    const auto all = render::scene_pipeline_base(key, m_library.targets());
    EXPECT_EQ(all.color_count, 2u) << "normal and id share the geometry target";
    EXPECT_EQ(all.color_formats[1], m_library.targets().geometry);
    EXPECT_EQ(all.color_formats[1], gpu::Format::RG32Uint);
    EXPECT_EQ(constant(all, render::SPEC_WRITE_NORMAL), 1u);
    EXPECT_EQ(constant(all, render::SPEC_WRITE_ID), 1u);
    key.targets = render::TARGET_ID;
    const auto id_only = render::scene_pipeline_base(key, m_library.targets());
    EXPECT_EQ(id_only.color_count, 2u) << "the id lives in the geometry target";
    EXPECT_EQ(id_only.color_formats[1], m_library.targets().geometry);
    EXPECT_NE(gpu::hash(colour_only), gpu::hash(all));
}

TEST_F(StylePrograms, CompiledShaderIsInTheShaderFolder) {
    EXPECT_TRUE(std::filesystem::exists(shader_dir() / "cel.frag.spv")) << shader_dir();
}

} // namespace
