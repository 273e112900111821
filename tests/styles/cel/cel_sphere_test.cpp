// Lit spheres: cel-hsl with n_s = 4 shows at most n_s + 1 lightness levels and keeps the hue of
// the plain render; cel-bands shows exactly the configured bands, each where the light intensity
// says. Sphere pixels are found through the object-id target. INK_TEST_IMAGES=<dir> saves the
// frames as PNGs.
#include "cel_harness.hpp"
#include "common/color_math.hpp"

#include <ink/render/camera.hpp>
#include <ink/render/procedural.hpp>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>

namespace {

using namespace ink;

constexpr std::uint32_t WIDTH = 640;
constexpr std::uint32_t HEIGHT = 256;

// Three spheres in a row with base colours in different hue sextants.
constexpr std::array<glm::vec4, 3> BASE_COLORS = {glm::vec4(0.85f, 0.32f, 0.22f, 1.0f),
                                                  glm::vec4(0.25f, 0.7f, 0.18f, 1.0f),
                                                  glm::vec4(0.2f, 0.3f, 0.9f, 1.0f)};
constexpr float SPACING = 2.3f;

class CelSphere : public test::CelRenderTest {
  protected:
    void SetUp() override {
        test::CelRenderTest::SetUp();
        if (IsSkipped()) {
            return;
        }
        auto mesh = m_renderer->add_mesh(render::make_sphere(1.0f, 96, 48));
        ASSERT_TRUE(mesh) << mesh.error().message;
        m_mesh = *mesh;
        ASSERT_TRUE(m_renderer->finish_uploads());
        scene::Camera camera;
        camera.yfov = 0.42f;
        m_view =
            render::camera_view(camera, render::look_at_world({0.0f, 1.5f, 10.5f}, glm::vec3(0.0f)),
                                static_cast<float>(WIDTH) / HEIGHT);
    }

    // One frame of the three spheres (ids 1..3), all in `style`.
    test::SceneFrame spheres(const test::CelLook& style, std::span<const render::GpuLight> lights,
                             bool white = false) {
        render::DrawList draws;
        for (std::uint32_t i = 0; i < BASE_COLORS.size(); ++i) {
            const glm::mat4 model = glm::translate(
                glm::mat4(1.0f), glm::vec3((static_cast<float>(i) - 1.0f) * SPACING, 0, 0));
            add_draw(draws, style, m_mesh, m_renderer->default_material(), i + 1,
                     white ? glm::vec4(1.0f) : BASE_COLORS[i], model, render::OBJECT_HAS_UV);
        }
        draws.sort();
        return render(draws, m_view, lights, {WIDTH, HEIGHT});
    }

    // Renders the spheres plain and in cel_hsl_4() under the studio lights and checks them with
    // check_hsl_spheres; the frames are saved as sphere_plain<suffix>, sphere_cel_hsl_4<suffix>.
    void check_hsl_against_plain(const std::string& suffix, float level_tolerance,
                                 float hue_quantum);

    MeshHandle m_mesh;
    render::RenderView m_view;
};

// The same spheres into an RGBA16F colour target: hue measured before 8-bit storage.
class CelSphereHalfFloat : public CelSphere {
  protected:
    [[nodiscard]] gpu::Format color_format() const override { return gpu::Format::RGBA16Float; }
};

// A key point light up and to the left and a dim directional fill, like inkwell-render's.
std::vector<render::GpuLight> studio_lights() {
    render::GpuLight key;
    key.position = glm::vec4(-6.0f, 7.0f, 8.0f, 1.0f);
    key.diffuse = glm::vec4(0.95f, 0.92f, 0.85f, 10000.0f);
    key.specular = glm::vec4(0.5f, 0.5f, 0.5f, 0.0f);
    key.ambient = glm::vec4(0.04f, 0.04f, 0.05f, 1.0f);
    render::GpuLight fill;
    fill.direction = glm::vec4(glm::normalize(glm::vec3(0.6f, -0.2f, -0.5f)), 0.0f);
    fill.diffuse = glm::vec4(0.12f, 0.13f, 0.16f, 1.0f);
    fill.ambient = glm::vec4(0.02f, 0.02f, 0.02f, 1.0f);
    return {key, fill};
}

test::CelLook cel_hsl_4() {
    test::CelLook hsl;
    hsl.style = "cel-hsl";
    hsl.params.shades = 4;
    hsl.params.dark_floor = 0.12f;
    return hsl;
}

// Checks a cel-hsl frame against the plain frame of the same scene, sphere by sphere: every
// pixel's lightness on one of the n_s + 1 levels (raised to the dark floor), at most n_s + 1 of
// them used, and the hue within 2 degrees of plain's where both have chroma > 0.1. Lightness may
// be `level_tolerance` off a level (storage rounding); `hue_quantum` (1/255 for RGBA8, 0 for the
// strict check) adds the most that rounding to that step can move a hue: 120 * q / C degrees per
// image.
void check_hsl_spheres(const test::SceneFrame& plain, const test::SceneFrame& cel,
                       const test::CelLook& style, float level_tolerance, float hue_quantum) {
    std::set<float> allowed;
    for (int k = 0; k <= style.params.shades; ++k) {
        allowed.insert(
            std::max(static_cast<float>(k) / style.params.shades, style.params.dark_floor));
    }
    for (std::uint32_t sphere = 1; sphere <= BASE_COLORS.size(); ++sphere) {
        std::map<float, int> level_pixels; // allowed level -> pixel count
        int pixels = 0;
        int off_level = 0;
        int hue_checked = 0;
        int hue_failures = 0;
        float worst_hue = 0.0f;
        std::ostringstream detail;
        for (std::uint32_t y = 0; y < cel.color.height; ++y) {
            for (std::uint32_t x = 0; x < cel.color.width; ++x) {
                if (cel.object(x, y) != sphere) {
                    continue;
                }
                ASSERT_EQ(plain.object(x, y), sphere) << "both frames cover the same pixels";
                ++pixels;
                const glm::vec3 c = glm::vec3(cel.color_at(x, y));
                const float l = 0.5f * (std::max({c.r, c.g, c.b}) + std::min({c.r, c.g, c.b}));
                const auto nearest =
                    std::min_element(allowed.begin(), allowed.end(), [&](float p, float q) {
                        return std::abs(p - l) < std::abs(q - l);
                    });
                if (std::abs(*nearest - l) > level_tolerance) {
                    if (off_level++ < 3) {
                        detail << " L=" << l << " at (" << x << "," << y << ")";
                    }
                } else {
                    ++level_pixels[*nearest];
                }
                const test::HueChroma hc = test::hue_chroma(c);
                const test::HueChroma hp = test::hue_chroma(glm::vec3(plain.color_at(x, y)));
                if (hc.chroma > 0.1f && hp.chroma > 0.1f) {
                    ++hue_checked;
                    float dh = std::abs(hc.hue - hp.hue);
                    dh = std::min(dh, 360.0f - dh);
                    const float rounding =
                        120.0f * hue_quantum * (1.0f / hc.chroma + 1.0f / hp.chroma);
                    worst_hue = std::max(worst_hue, dh);
                    if (dh > 2.0f + rounding && hue_failures++ < 3) {
                        detail << " hue " << hc.hue << " vs plain " << hp.hue << " at (" << x << ","
                               << y << ")";
                    }
                }
            }
        }
        ASSERT_GT(pixels, 4000) << "sphere " << sphere << " is in view";
        EXPECT_EQ(off_level, 0) << "sphere " << sphere
                                << ": pixels off the n_s + 1 levels:" << detail.str();
        EXPECT_LE(level_pixels.size(), static_cast<std::size_t>(style.params.shades + 1))
            << "sphere " << sphere;
        EXPECT_GE(level_pixels.size(), 3u) << "sphere " << sphere << ": the light spans levels";
        EXPECT_GT(hue_checked, pixels / 2) << "sphere " << sphere << ": most of it is coloured";
        EXPECT_EQ(hue_failures, 0)
            << "sphere " << sphere << ": worst hue shift " << worst_hue << detail.str();
        std::printf("[ sphere %u ] %d px, %zu lightness levels, hue compared on %d px, worst "
                    "shift %.3f deg\n",
                    sphere, pixels, level_pixels.size(), hue_checked, worst_hue);
    }
}

void CelSphere::check_hsl_against_plain(const std::string& suffix, float level_tolerance,
                                        float hue_quantum) {
    const auto lights = studio_lights();
    test::CelLook plain;
    plain.style = "plain";
    const test::CelLook hsl = cel_hsl_4();
    const test::SceneFrame a = spheres(plain, lights);
    const test::SceneFrame b = spheres(hsl, lights);
    ASSERT_FALSE(a.color.bytes.empty());
    ASSERT_FALSE(b.color.bytes.empty());
    ASSERT_EQ(b.color.format, color_format());
    test::save_test_image(a.color, "sphere_plain" + suffix);
    test::save_test_image(b.color, "sphere_cel_hsl_4" + suffix);
    check_hsl_spheres(a, b, hsl, level_tolerance, hue_quantum);
}

TEST_F(CelSphere, CelHslFourShadesShowsAtMostFiveLightnessLevelsAndThePlainHue) {
    check_hsl_against_plain("", 2.0f / 255.0f, 1.0f / 255.0f);
}

TEST_F(CelSphereHalfFloat, CelHslHueIsWithinTwoDegreesOfPlainBeforeEightBitStorage) {
    // Half floats keep 11 significant bits: at most 0.3 degree of hue at chroma 0.1, which the
    // strict 2 degrees has to absorb.
    check_hsl_against_plain("_half", 1e-3f, 0.0f);
}

// Directional light only, no ambient, so the band intensity is srgb_encode(N.L).
std::vector<render::GpuLight> side_light(glm::vec3& to_light) {
    render::GpuLight l;
    const glm::vec3 travel = glm::normalize(glm::vec3(-0.8f, -0.45f, -0.6f));
    to_light = -travel;
    l.direction = glm::vec4(travel, 0.0f);
    l.diffuse = glm::vec4(1.0f, 1.0f, 1.0f, 1.0f);
    l.specular = glm::vec4(0.0f);
    l.ambient = glm::vec4(0.0f);
    return {l};
}

class CelBandsSphere : public CelSphere, public ::testing::WithParamInterface<int> {};

TEST_P(CelBandsSphere, ShowsExactlyTheConfiguredBandsWhereTheLightSaysSo) {
    const int bands = GetParam();
    test::CelLook style;
    style.style = "cel-bands";
    style.params.bands = static_cast<std::uint8_t>(bands);
    style.params.thresholds.fill(1.0f);
    for (int i = 0; i + 1 < bands; ++i) {
        style.params.thresholds[static_cast<std::size_t>(i)] =
            static_cast<float>(i + 1) / static_cast<float>(bands);
    }
    // Distinct band colours, none the white background (on a white base the pixel is the band
    // colour).
    const std::array<glm::vec3, 4> palette = {
        glm::vec3(0.2f, 0.22f, 0.4f), glm::vec3(0.45f, 0.4f, 0.6f), glm::vec3(0.8f, 0.62f, 0.5f),
        glm::vec3(1.0f, 0.88f, 0.45f)};
    for (int i = 0; i < bands; ++i) {
        style.params.band_colors[static_cast<std::size_t>(i)] =
            palette[static_cast<std::size_t>(4 - bands + i)];
    }
    glm::vec3 to_light;
    const auto lights = side_light(to_light);
    const test::SceneFrame f = spheres(style, lights, true);
    ASSERT_FALSE(f.color.bytes.empty());
    test::save_test_image(f.color, "sphere_cel_bands_" + std::to_string(bands));

    const glm::mat3 view_to_world = glm::transpose(glm::mat3(m_view.view));
    const glm::vec4 thresholds(style.params.thresholds[0], style.params.thresholds[1],
                               style.params.thresholds[2], style.params.thresholds[3]);
    std::set<std::array<int, 3>> colours;
    std::vector<int> band_pixels(static_cast<std::size_t>(bands), 0);
    int pixels = 0;
    int unknown = 0;
    int wrong_band = 0;
    for (std::uint32_t y = 0; y < HEIGHT; ++y) {
        for (std::uint32_t x = 0; x < WIDTH; ++x) {
            if (f.object(x, y) == 0) {
                continue;
            }
            ++pixels;
            const glm::u8vec4 c = f.rgba(x, y);
            colours.insert({c.r, c.g, c.b});
            int band = -1;
            for (int i = 0; i < bands; ++i) {
                const glm::vec3 want =
                    style.params.band_colors[static_cast<std::size_t>(i)] * 255.0f;
                if (std::abs(c.r - want.r) <= 1.0f && std::abs(c.g - want.g) <= 1.0f &&
                    std::abs(c.b - want.b) <= 1.0f) {
                    band = i;
                }
            }
            if (band < 0) {
                ++unknown;
                continue;
            }
            ++band_pixels[static_cast<std::size_t>(band)];
            // The band the CPU reference picks from this pixel's normal. The geometry target
            // holds normals within 0.94 degrees (octahedral, two snorm8): a pixel whose normal
            // could select another band within 1 degree, or lies within 0.02 of a threshold,
            // may go either way.
            const glm::vec3 n = glm::normalize(view_to_world * f.view_normal(x, y));
            const float angle = std::acos(std::clamp(glm::dot(n, to_light), -1.0f, 1.0f));
            const auto intensity_at = [&](float a) {
                const float ndl = std::cos(std::clamp(a, 0.0f, glm::pi<float>()));
                return styles::color::band_intensity(glm::vec3(std::max(ndl, 0.0f)));
            };
            const float intensity = intensity_at(angle);
            const float step = glm::radians(1.0f);
            const bool near_threshold =
                styles::color::band_index(intensity_at(angle - step), thresholds, bands) !=
                    styles::color::band_index(intensity_at(angle + step), thresholds, bands) ||
                std::any_of(style.params.thresholds.begin(),
                            style.params.thresholds.begin() + (bands - 1),
                            [&](float t) { return std::abs(intensity - t) < 0.02f; });
            if (!near_threshold &&
                styles::color::band_index(intensity, thresholds, bands) != band) {
                ++wrong_band;
            }
        }
    }
    ASSERT_GT(pixels, 6000);
    EXPECT_EQ(unknown, 0) << "every sphere pixel is one of the band colours";
    EXPECT_EQ(colours.size(), static_cast<std::size_t>(bands)) << "exactly the configured bands";
    for (int i = 0; i < bands; ++i) {
        EXPECT_GT(band_pixels[static_cast<std::size_t>(i)], pixels / 100)
            << "band " << i << " is visible";
    }
    EXPECT_EQ(wrong_band, 0) << "pixels in another band than their light intensity selects";
}

INSTANTIATE_TEST_SUITE_P(BandCounts, CelBandsSphere, ::testing::Values(1, 2, 3, 4),
                         [](const ::testing::TestParamInfo<int>& p) {
                             return std::to_string(p.param) + "_bands";
                         });

} // namespace
