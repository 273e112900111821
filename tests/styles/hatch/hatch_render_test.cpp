// GPU tests of hatch and combined on lavapipe with validation on (any message fails). A lit
// white sphere is rendered plain and hatched; pixels are binned by the plain render's lightness
// and each bin's mean hatched brightness is compared with the tone the blend's C++ reference
// (tam_math) gives there. combined is checked against hatch x cel pixel by pixel; the light
// sweeps over 60 frames to bound tone popping; meshes without UVs (a sphere, the corpus teapot)
// go triplanar with no brightness step in the blend zones. INK_TEST_IMAGES=<dir> saves frames.
#include "cel_harness.hpp"
#include "common/color_math.hpp"
#include "common/tam_math.hpp"
#include "hatch/hatch_style.hpp"

#include <ink/assets/gltf_loader.hpp>
#include <ink/render/camera.hpp>
#include <ink/render/procedural.hpp>
#include <ink/styles/builtin.hpp>
#include <ink/test/gltf_corpus.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace ink;
using styles::HatchBlend;
using styles::HatchParams;

constexpr std::uint32_t SIZE = 512;
constexpr int BINS = 8;
/// The bound: each bin's mean within 5 % of the tone the blend should give.
constexpr double TONE_TOLERANCE = 0.05;

constexpr std::array<HatchBlend, 3> BLENDS = {HatchBlend::TwoTone, HatchBlend::Table1,
                                              HatchBlend::SixWay};
const char* blend_name(HatchBlend b) {
    return b == HatchBlend::TwoTone ? "two-tone" : (b == HatchBlend::Table1 ? "table1" : "six-way");
}

// A white directional light from the upper left, no ambient or specular: lightness runs from 1
// facing the light to 0 at the terminator and beyond.
render::GpuLight key_light(float azimuth_deg = 40.0f) {
    const float a = glm::radians(azimuth_deg);
    const glm::vec3 towards_light = glm::normalize(glm::vec3(-std::sin(a), 0.55f, std::cos(a)));
    render::GpuLight l;
    l.position = glm::vec4(0.0f); // directional
    l.direction = glm::vec4(-towards_light, 0.0f);
    l.diffuse = glm::vec4(1.0f, 1.0f, 1.0f, 1.0f);
    l.specular = glm::vec4(0.0f);
    l.ambient = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    return l;
}

using Params = std::function<void(ecs::World&, ecs::Entity)>;

Params hatch(HatchParams p = {}) {
    return [p](ecs::World& w, ecs::Entity e) { w.emplace<HatchParams>(e, p); };
}

Params none() {
    return [](ecs::World&, ecs::Entity) {};
}

// Mean brightness of the hatched image and of the reference tone, per lightness bin.
struct ToneBins {
    std::array<double, BINS> hatched{};
    std::array<double, BINS> expected{};
    std::array<int, BINS> pixels{};
};

class HatchRender : public test::CelRenderTest {
  protected:
    void SetUp() override {
        test::CelRenderTest::SetUp();
        if (IsSkipped()) {
            return;
        }
        scene::MeshData sphere = render::make_sphere(1.0f, 128, 64);
        auto uv = m_renderer->add_mesh(sphere);
        ASSERT_TRUE(uv) << uv.error().message;
        m_sphere = *uv;
        sphere.has_uv = false;
        auto no_uv = m_renderer->add_mesh(sphere);
        ASSERT_TRUE(no_uv) << no_uv.error().message;
        m_sphere_no_uv = *no_uv;
        ASSERT_TRUE(m_renderer->finish_uploads());
        auto default_tam = styles::add_tam(m_styles, "hatch"); // loads the default TAM now
        ASSERT_TRUE(default_tam) << default_tam.error().message;
        ASSERT_EQ(*default_tam, styles::TamSet::DEFAULT);
        scene::Camera camera;
        camera.yfov = 0.75f;
        m_view = render::camera_view(
            camera, render::look_at_world({0.0f, 0.0f, 3.1f}, glm::vec3(0.0f)), 1.0f);
    }

    // One frame of a white unit sphere (object id 1) in `style`.
    test::SceneFrame sphere(const std::string& style, const Params& params,
                            const render::GpuLight& light = key_light(), bool with_uv = true,
                            const std::string& save_as = "") {
        render::DrawList draws;
        add_styled_draw(draws, style, params, with_uv ? m_sphere : m_sphere_no_uv,
                        m_renderer->default_material(), 1, glm::vec4(1.0f), glm::mat4(1.0f),
                        with_uv ? render::OBJECT_HAS_UV : 0u, with_uv ? 0 : render::KEY_NO_UV);
        const render::GpuLight lights[] = {light};
        test::SceneFrame f = render(draws, m_view, lights, {SIZE, SIZE});
        if (!save_as.empty()) {
            test::save_test_image(f.color, save_as);
        }
        return f;
    }

    [[nodiscard]] styles::TamSet& tams() const {
        return dynamic_cast<const styles::HatchStyle&>(*m_styles.find(*m_styles.id_named("hatch")))
            .tams();
    }

    // Bins the pixels of object `id` by the plain frame's lightness.
    ToneBins bins(const test::SceneFrame& plain, const test::SceneFrame& hatched, HatchBlend blend,
                  std::uint16_t tam = styles::TamSet::DEFAULT, std::uint32_t id = 1) const {
        const std::vector<float> nodes = tams().node_brightness(tam);
        const int tones = tams().tones(tam);
        ToneBins b;
        for (std::uint32_t y = 0; y < SIZE; ++y) {
            for (std::uint32_t x = 0; x < SIZE; ++x) {
                if (plain.object(x, y) != id) {
                    continue;
                }
                const float l = styles::tam_math::lightness(glm::vec3(plain.color_at(x, y)));
                const int bin = std::min(BINS - 1, static_cast<int>(l * BINS));
                b.hatched[bin] += hatched.color_at(x, y).r;
                b.expected[bin] += styles::tam_math::blend_brightness(
                    styles::tam_math::ladder(blend, l, tones), nodes);
                ++b.pixels[bin];
            }
        }
        for (int i = 0; i < BINS; ++i) {
            if (b.pixels[i] > 0) {
                b.hatched[i] /= b.pixels[i];
                b.expected[i] /= b.pixels[i];
            }
        }
        return b;
    }

    MeshHandle m_sphere;
    MeshHandle m_sphere_no_uv;
    render::RenderView m_view;
};

TEST_F(HatchRender, ToneFollowsLightnessAsEachBlendSays) {
    const test::SceneFrame plain = sphere("plain", none(), key_light(), true, "hatch_plain");
    ASSERT_FALSE(plain.color.bytes.empty());
    for (HatchBlend blend : BLENDS) {
        HatchParams p;
        p.blend = blend;
        const test::SceneFrame h =
            sphere("hatch", hatch(p), key_light(), true, std::string("hatch_") + blend_name(blend));
        ASSERT_FALSE(h.color.bytes.empty());
        const ToneBins b = bins(plain, h, blend);
        double worst = 0.0;
        for (int i = 0; i < BINS; ++i) {
            ASSERT_GT(b.pixels[i], 2000) << "bin " << i << " has too few pixels to measure";
            const double error = std::abs(b.hatched[i] - b.expected[i]);
            worst = std::max(worst, error);
            EXPECT_LE(error, TONE_TOLERANCE)
                << blend_name(blend) << " bin " << i << ": mean " << b.hatched[i] << ", the blend "
                << "gives " << b.expected[i] << " (" << b.pixels[i] << " px)";
            if (i > 0) {
                EXPECT_GT(b.hatched[i], b.hatched[i - 1])
                    << blend_name(blend) << ": brightness rises with lightness (bin " << i << ")";
            }
        }
        // The whole tone range: the darkest node in the darkest bin, paper in the brightest.
        const std::vector<float> nodes = tams().node_brightness(styles::TamSet::DEFAULT);
        const double darkest = blend == HatchBlend::SixWay ? nodes[6] : nodes[7];
        EXPECT_LE(b.hatched[0], darkest + 0.1) << blend_name(blend);
        EXPECT_GE(b.hatched[BINS - 1], 0.85) << blend_name(blend);
        std::printf("[ measured ] %s: worst bin off by %.4f; darkest bin %.3f, brightest %.3f\n",
                    blend_name(blend), worst, b.hatched[0], b.hatched[BINS - 1]);
    }
}

TEST_F(HatchRender, BlendsGiveDifferentImages) {
    std::vector<test::SceneFrame> frames;
    for (HatchBlend blend : BLENDS) {
        HatchParams p;
        p.blend = blend;
        frames.push_back(sphere("hatch", hatch(p)));
        ASSERT_FALSE(frames.back().color.bytes.empty());
    }
    for (std::size_t a = 0; a < frames.size(); ++a) {
        for (std::size_t b = a + 1; b < frames.size(); ++b) {
            double diff = 0.0;
            for (std::size_t i = 0; i < frames[a].color.bytes.size(); i += 4) {
                diff += std::abs(frames[a].color.bytes[i] - frames[b].color.bytes[i]) / 255.0;
            }
            diff /= static_cast<double>(SIZE * SIZE);
            EXPECT_GT(diff, 0.005) << blend_name(BLENDS[a]) << " vs " << blend_name(BLENDS[b]);
        }
    }
}

TEST_F(HatchRender, CombinedIsHatchTimesCelPixelForPixel) {
    const test::SceneFrame h = sphere("hatch", hatch());
    ASSERT_FALSE(h.color.bytes.empty());
    const std::pair<const char*, styles::CelModel> models[] = {
        {"cel-rgb", styles::CelModel::Rgb},
        {"cel-hsl", styles::CelModel::Hsl},
        {"cel-bands", styles::CelModel::Bands}};
    for (const auto& [cel_style, model] : models) {
        const test::SceneFrame cel = sphere(cel_style, none());
        styles::CombinedParams c;
        c.cel = model;
        const test::SceneFrame combined = sphere(
            "combined",
            [c](ecs::World& w, ecs::Entity e) {
                w.emplace<HatchParams>(e);
                w.emplace<styles::CombinedParams>(e, c);
            },
            key_light(), true, std::string("combined_") + cel_style);
        ASSERT_FALSE(combined.color.bytes.empty());
        int worst = 0;
        int checked = 0;
        double differs_from_hatch = 0.0;
        for (std::uint32_t y = 0; y < SIZE; ++y) {
            for (std::uint32_t x = 0; x < SIZE; ++x) {
                if (h.object(x, y) != 1) {
                    continue;
                }
                for (int ch = 0; ch < 3; ++ch) {
                    const double want = h.rgba(x, y)[ch] * cel.rgba(x, y)[ch] / 255.0;
                    const int d = std::abs(static_cast<int>(std::lround(want)) -
                                           static_cast<int>(combined.rgba(x, y)[ch]));
                    worst = std::max(worst, d);
                    differs_from_hatch += std::abs(combined.rgba(x, y)[ch] - h.rgba(x, y)[ch]);
                }
                ++checked;
            }
        }
        ASSERT_GT(checked, 50000);
        // Two 8-bit roundings (hatch and cel stored, combined stored): 1 level, and a product
        // rounded twice.
        EXPECT_LE(worst, 2) << cel_style << ": combined = hatch x cel (eq. 16), in levels of 255";
        EXPECT_GT(differs_from_hatch / checked, 3.0) << cel_style << ": the cel colour shows";
        std::printf("[ measured ] combined with %s: worst difference from hatch x cel %d/255\n",
                    cel_style, worst);
    }
    // The paper's other order quantizes the hatched colour: a different image.
    styles::CombinedParams first_hatch;
    first_hatch.order = styles::CombineOrder::HatchThenCel;
    const test::SceneFrame other = sphere(
        "combined",
        [first_hatch](ecs::World& w, ecs::Entity e) {
            w.emplace<styles::CombinedParams>(e, first_hatch);
        },
        key_light(), true, "combined_hatch_then_cel");
    const test::SceneFrame usual = sphere("combined", none());
    int changed = 0;
    for (std::size_t i = 0; i < usual.color.bytes.size(); ++i) {
        changed += std::abs(usual.color.bytes[i] - other.color.bytes[i]) > 8 ? 1 : 0;
    }
    EXPECT_GT(changed, 5000) << "hatch-then-cel differs from cel-then-hatch";
}

// The tone `blend` should give at a pixel of a frame of the white sphere under `light`, from
// its normal target (lightness = encoded N.L: white light, no ambient or specular).
double reference_tone(const test::SceneFrame& f, std::uint32_t x, std::uint32_t y,
                      const glm::mat4& view, const render::GpuLight& light, HatchBlend blend,
                      const std::vector<float>& nodes) {
    const glm::vec3 n = glm::normalize(glm::transpose(glm::mat3(view)) * f.view_normal(x, y));
    const float ndl = std::max(0.0f, glm::dot(n, -glm::normalize(glm::vec3(light.direction))));
    const float l = styles::color::srgb_encode(glm::vec3(ndl)).r;
    return styles::tam_math::blend_brightness(styles::tam_math::ladder(blend, l, 6), nodes);
}

// While the light turns by `step` degrees a frame over 60 frames: the largest change between
// consecutive frames of an 8x8 block's mean brightness, in the hatched frame (`raw`) and beyond
// what the block's reference tone changes by (`excess`: tone popping). Blocks wholly on the
// sphere.
struct BlockSteps {
    double raw = 0.0;
    double excess = 0.0;
};

BlockSteps block_steps(HatchRender& t, HatchBlend blend,
                       const std::function<test::SceneFrame(const render::GpuLight&)>& frame_at,
                       const glm::mat4& view, const std::vector<float>& nodes, float step) {
    constexpr std::uint32_t B = 8;
    std::vector<glm::dvec2> last; // (hatched, reference) per block; negative off the sphere
    BlockSteps worst;
    for (int i = 0; i < 60; ++i) {
        const render::GpuLight light = key_light(20.0f + step * static_cast<float>(i));
        const test::SceneFrame f = frame_at(light);
        if (f.color.bytes.empty() || t.HasFatalFailure()) {
            return {1.0, 1.0};
        }
        std::vector<glm::dvec2> blocks;
        for (std::uint32_t by = 0; by + B <= SIZE; by += B) {
            for (std::uint32_t bx = 0; bx + B <= SIZE; bx += B) {
                glm::dvec2 sum(0.0);
                bool inside = true;
                for (std::uint32_t y = by; y < by + B && inside; ++y) {
                    for (std::uint32_t x = bx; x < bx + B && inside; ++x) {
                        inside = f.object(x, y) == 1;
                        sum += glm::dvec2(f.color_at(x, y).r,
                                          reference_tone(f, x, y, view, light, blend, nodes));
                    }
                }
                blocks.push_back(inside ? sum / static_cast<double>(B * B) : glm::dvec2(-1.0));
            }
        }
        for (std::size_t k = 0; k < blocks.size() && !last.empty(); ++k) {
            if (blocks[k].x >= 0.0 && last[k].x >= 0.0) {
                const glm::dvec2 d = blocks[k] - last[k];
                worst.raw = std::max(worst.raw, std::abs(d.x));
                worst.excess = std::max(worst.excess, std::abs(d.x - d.y));
            }
        }
        last = std::move(blocks);
    }
    return worst;
}

TEST_F(HatchRender, NoToneJumpsAsTheLightMovesSlowly) {
    // Measured on lavapipe (docs/styles.md), 0.5 degrees a frame: blocks change by up to 0.07
    // where the terminator sweeps over them (the lighting itself is that steep there), but by at
    // most 0.049 more than their reference tone does (the strokes a block holds at its mip are
    // not exactly the tile's mean). Picking the nearest tone instead of blending would jump by a
    // whole tone step (1/7 to 1/6) where a block crosses a threshold.
    constexpr double BOUND = 0.06;
    const std::vector<float> nodes = tams().node_brightness(styles::TamSet::DEFAULT);
    for (HatchBlend blend : BLENDS) {
        HatchParams p;
        p.blend = blend;
        const BlockSteps worst = block_steps(
            *this, blend,
            [&](const render::GpuLight& light) { return sphere("hatch", hatch(p), light); },
            m_view.view, nodes, 0.5f);
        EXPECT_LE(worst.excess, BOUND) << blend_name(blend);
        std::printf("[ measured ] %s: largest 8x8 block step between frames %.4f, beyond the "
                    "reference tone's %.4f\n",
                    blend_name(blend), worst.raw, worst.excess);
    }
}

// Mean of (hatched - the blend's tone) in the pure zones (one plane's weight > 0.97) and the
// blend zones (largest weight in 0.5 .. 0.8) of the object-space triplanar weights, from the
// normal target and the object's model matrix.
struct ZoneResidual {
    double pure = 0.0;
    double blended = 0.0;
    int pure_px = 0;
    int blended_px = 0;
};

ZoneResidual zone_residual(const test::SceneFrame& plain, const test::SceneFrame& hatched,
                           const std::vector<float>& nodes, const glm::mat4& view,
                           const glm::mat4& model, int width, int height) {
    ZoneResidual z;
    // View-space normal to object space, as hatch.frag weighs the planes (M^T n).
    const glm::mat3 to_object = glm::transpose(glm::mat3(model)) * glm::transpose(glm::mat3(view));
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const auto ux = static_cast<std::uint32_t>(x);
            const auto uy = static_cast<std::uint32_t>(y);
            if (plain.object(ux, uy) == 0) {
                continue;
            }
            const glm::vec3 a = glm::abs(glm::normalize(to_object * plain.view_normal(ux, uy)));
            glm::vec3 w = a * a;
            w = w * w;
            w /= w.x + w.y + w.z;
            const float m = std::max({w.x, w.y, w.z});
            const float l = styles::tam_math::lightness(glm::vec3(plain.color_at(ux, uy)));
            if (l < 0.05f || l > 0.95f) {
                continue; // solid ink or paper: no pattern to blend
            }
            const double r = hatched.color_at(ux, uy).r -
                             styles::tam_math::blend_brightness(
                                 styles::tam_math::ladder(HatchBlend::TwoTone, l, 6), nodes);
            if (m > 0.97f) {
                z.pure += r;
                ++z.pure_px;
            } else if (m > 0.5f && m < 0.8f) {
                z.blended += r;
                ++z.blended_px;
            }
        }
    }
    z.pure /= std::max(1, z.pure_px);
    z.blended /= std::max(1, z.blended_px);
    return z;
}

// Measured (docs/styles.md): the blend zones sit within 0.02 of the pure zones' brightness.
constexpr double SEAM_BOUND = 0.04;

TEST_F(HatchRender, MeshesWithoutUvsGoTriplanarWithNoSeam) {
    HatchParams object;
    object.coords = styles::HatchCoords::Object;
    const test::SceneFrame automatic = sphere("hatch", hatch(), key_light(), false, "hatch_no_uv");
    const test::SceneFrame explicit_object = sphere("hatch", hatch(object), key_light(), false);
    const test::SceneFrame with_uv = sphere("hatch", hatch(), key_light(), true);
    ASSERT_FALSE(automatic.color.bytes.empty());
    EXPECT_EQ(automatic.color.bytes, explicit_object.color.bytes)
        << "no UVs: uv coordinates become object-space triplanar by themselves";
    EXPECT_NE(with_uv.color.bytes, automatic.color.bytes) << "a mesh with UVs uses them";
    const test::SceneFrame plain = sphere("plain", none(), key_light(), false);
    const ZoneResidual z =
        zone_residual(plain, automatic, tams().node_brightness(styles::TamSet::DEFAULT),
                      m_view.view, glm::mat4(1.0f), SIZE, SIZE);
    ASSERT_GT(z.pure_px, 5000);
    ASSERT_GT(z.blended_px, 5000);
    EXPECT_LE(std::abs(z.blended - z.pure), SEAM_BOUND)
        << "brightness step between pure and blended zones: pure " << z.pure << ", blended "
        << z.blended;
    EXPECT_LE(std::abs(z.pure), TONE_TOLERANCE) << "triplanar keeps the tone";
    std::printf("[ measured ] sphere: residual pure %.4f (%d px), blend zones %.4f (%d px)\n",
                z.pure, z.pure_px, z.blended, z.blended_px);
}

TEST_F(HatchRender, TheTeapotWithoutUvsRendersHatchedWithNoSeam) {
    const std::filesystem::path path = test::corpus_dir() / "models" / "teapot" / "teapot.gltf";
    if (!std::filesystem::exists(path)) {
        GTEST_SKIP() << "corpus teapot absent: " << path;
    }
    auto model = assets::load_gltf(path);
    ASSERT_TRUE(model) << model.error().message;
    std::vector<MeshHandle> meshes;
    for (const scene::MeshData& m : model->meshes) {
        EXPECT_FALSE(m.has_uv) << "the teapot has no UVs";
        auto h = m_renderer->add_mesh(m);
        ASSERT_TRUE(h) << h.error().message;
        meshes.push_back(*h);
    }
    ASSERT_TRUE(m_renderer->finish_uploads());
    const glm::vec3 lo = model->bounds_min;
    const glm::vec3 hi = model->bounds_max;
    const render::RenderView view = render::frame_bounds(lo, hi, 1.0f, {0.0f, -0.3f, -1.0f});
    // The default scale: a quarter of hatch_scale per object-space unit, about six tiles across
    // the teapot (6.4 units long in its own space; its node scales it by 10).
    const HatchParams p;
    glm::mat4 model_matrix(1.0f);
    const auto frame = [&](const std::string& style, const Params& params) {
        render::DrawList draws;
        for (const assets::Node& node : model->nodes) {
            for (std::uint32_t m : node.meshes) {
                add_styled_draw(draws, style, params, meshes[m], m_renderer->default_material(), 1,
                                glm::vec4(1.0f), node.world, 0u, render::KEY_NO_UV);
            }
        }
        const render::GpuLight lights[] = {key_light()};
        return render(draws, view, lights, {SIZE, SIZE});
    };
    for (const assets::Node& node : model->nodes) {
        if (!node.meshes.empty()) {
            model_matrix = node.world; // one node draws the teapot (scaled by 10)
        }
    }
    const test::SceneFrame plain = frame("plain", none());
    const test::SceneFrame hatched = frame("hatch", hatch(p));
    test::save_test_image(hatched.color, "hatch_teapot");
    ASSERT_FALSE(hatched.color.bytes.empty());
    const ZoneResidual z =
        zone_residual(plain, hatched, tams().node_brightness(styles::TamSet::DEFAULT), view.view,
                      model_matrix, SIZE, SIZE);
    ASSERT_GT(z.pure_px, 2000);
    ASSERT_GT(z.blended_px, 2000);
    EXPECT_LE(std::abs(z.blended - z.pure), SEAM_BOUND)
        << "pure " << z.pure << ", blended " << z.blended;
    EXPECT_LE(std::abs(z.pure), TONE_TOLERANCE);
    std::printf("[ measured ] teapot: residual pure %.4f (%d px), blend zones %.4f (%d px)\n",
                z.pure, z.pure_px, z.blended, z.blended_px);
}

TEST_F(HatchRender, EmittingObjectsGlowInEveryStyle) {
    // The same white sphere with and without a red emission (KEY_EMISSIVE, as object_key_flags
    // sets it for an emitting material): every style shows it redder.
    const auto mean_red_over_green = [&](const std::string& style, bool emits) {
        render::DrawList draws;
        add_styled_draw(
            draws, style, [](ecs::World&, ecs::Entity) {}, m_sphere, m_renderer->default_material(),
            1, glm::vec4(1.0f), glm::mat4(1.0f), render::OBJECT_HAS_UV,
            emits ? render::KEY_EMISSIVE : 0);
        if (emits) {
            draws.objects.back().emissive = {0.4f, 0.0f, 0.0f, 0.0f};
        }
        const render::GpuLight lights[] = {test::ambient_only_light(0.3f)};
        const test::SceneFrame f = render(draws, m_view, lights, {SIZE, SIZE});
        double sum = 0.0;
        std::size_t n = 0;
        for (std::uint32_t y = 0; y < SIZE; ++y) {
            for (std::uint32_t x = 0; x < SIZE; ++x) {
                if (f.object(x, y) == 1) {
                    const glm::vec4 c = f.color_at(x, y);
                    sum += c.r - c.g;
                    ++n;
                }
            }
        }
        return n > 0 ? sum / double(n) : 0.0;
    };
    for (const char* style : {"plain", "cel-rgb", "cel-hsl", "cel-bands", "hatch", "combined"}) {
        const double dark = mean_red_over_green(style, false);
        const double glowing = mean_red_over_green(style, true);
        std::printf("[ %s ] red - green: %.3f without emission, %.3f with\n", style, dark, glowing);
        EXPECT_NEAR(dark, 0.0, 0.02) << style << ": a white sphere under white light is grey";
        EXPECT_GT(glowing, dark + 0.1) << style << ": the emission shows";
    }
}

TEST_F(HatchRender, EachObjectDrawsFromItsOwnTam) {
    // (crosshatch shares its light tones with hatch: its cross strokes start at tone 3.)
    auto stipple = styles::add_tam(m_styles, "stipple");
    auto cross = styles::add_tam(m_styles, "splotch");
    ASSERT_TRUE(stipple && cross);
    // Two spheres in one frame, one per TAM, both uploaded into the one array.
    const auto frame = [&](const std::string& style, std::uint16_t left, std::uint16_t right) {
        render::DrawList draws;
        const std::uint16_t tam[] = {left, right};
        for (std::uint32_t i = 0; i < 2; ++i) {
            HatchParams p;
            p.tam = tam[i];
            add_styled_draw(
                draws, style, hatch(p), m_sphere, m_renderer->default_material(), i + 1,
                glm::vec4(1.0f),
                glm::scale(glm::translate(glm::mat4(1.0f), {i == 0 ? -0.55f : 0.55f, 0.0f, 0.0f}),
                           glm::vec3(0.5f)),
                render::OBJECT_HAS_UV);
        }
        const render::GpuLight lights[] = {key_light()};
        return render(draws, m_view, lights, {SIZE, SIZE});
    };
    // The first frame uploads; the style data of this frame was written before: draw again.
    (void)frame("hatch", *stipple, *cross);
    const test::SceneFrame mixed = frame("hatch", *stipple, *cross);
    test::save_test_image(mixed.color, "hatch_two_tams");
    const test::SceneFrame plain = frame("plain", 0, 0);
    const test::SceneFrame both_default = frame("hatch", 0, 0);
    for (std::uint32_t id = 1; id <= 2; ++id) {
        const std::uint16_t tam = id == 1 ? *stipple : *cross;
        ASSERT_TRUE(tams().uploaded(tam));
        int px = 0;
        int differ = 0;
        double hatched = 0.0;
        double expected = 0.0;
        const std::vector<float> nodes = tams().node_brightness(tam);
        for (std::uint32_t y = 0; y < SIZE; ++y) {
            for (std::uint32_t x = 0; x < SIZE; ++x) {
                if (plain.object(x, y) != id) {
                    continue;
                }
                const float l = styles::tam_math::lightness(glm::vec3(plain.color_at(x, y)));
                hatched += mixed.color_at(x, y).r;
                expected += styles::tam_math::blend_brightness(
                    styles::tam_math::ladder(HatchBlend::TwoTone, l, 6), nodes);
                differ += mixed.rgba(x, y).r != both_default.rgba(x, y).r ? 1 : 0;
                ++px;
            }
        }
        ASSERT_GT(px, 10000);
        EXPECT_NEAR(hatched / px, expected / px, TONE_TOLERANCE) << "sphere " << id;
        EXPECT_GT(differ, px / 4) << "sphere " << id << " is not drawn with the default TAM";
    }
}

} // namespace
