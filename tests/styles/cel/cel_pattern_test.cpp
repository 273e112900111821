// GPU = CPU reference: a full-screen surface whose base colour sweeps hue (x), saturation (four
// tiles down the image) and lightness (down each tile) is rendered through each cel model (and
// plain), and every pixel is compared with styles/common/color_math: at most 2/255 per channel.
//
// The lit colour is known exactly: the only light is ambient (L_diff = L_spec = 0), so
// lit = base * ambient. The surface is a grid of CELLS x CELLS pixel-aligned quads, one object
// each, whose base colours come from ObjectData as floats, so shader and reference start from the
// same numbers. (A texture drawn 1:1 does not: the renderer's samplers enable anisotropic
// filtering even for nearest filtering, and lavapipe then mixes in neighbouring texels, badly
// along the diagonal x = y.) Eq. 3 is a step function: a value within float noise of a step could
// land on either side on two correct implementations, so colours whose quantizer inputs lie
// within MARGIN of a step are moved slightly first (the test prints how many).
#include "cel_harness.hpp"
#include "common/color_math.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <sstream>
#include <string_view>

namespace {

using namespace ink;
using namespace ink::styles::color;

constexpr std::uint32_t CELLS = 96; // colours per side
constexpr std::uint32_t BLOCK = 4;  // pixels per cell and side
constexpr std::uint32_t SIZE = CELLS * BLOCK;
constexpr std::uint32_t TILES = 4; // saturation tiles 1, 2/3, 1/3, 0
constexpr float MARGIN = 1e-4f;    // distance from a quantizer step (see above)
constexpr float TOLERANCE = 2.0f;  // per channel, in 1/255

struct PatternCase {
    const char* name;
    std::string_view model; ///< style name
    int shades;
    float ambient;
    float dark_floor = 0.12f; ///< CelParams::dark_floor (the default unless a case says)
    float alpha = 1.0f;       ///< the material's alpha (the draws are opaque)
};

std::ostream& operator<<(std::ostream& os, const PatternCase& c) {
    return os << c.name;
}

test::CelLook style_of(const PatternCase& c) {
    test::CelLook s;
    s.style = c.model;
    s.params.shades = static_cast<std::uint8_t>(c.shades);
    s.params.dark_floor = c.dark_floor;
    if (c.model == "cel-bands") {
        s.params.bands = 4;
        s.params.thresholds = {0.3f, 0.6f, 0.85f, 1.0f};
        s.params.band_colors = {glm::vec3(0.25f, 0.3f, 0.5f), glm::vec3(0.55f, 0.5f, 0.7f),
                                glm::vec3(0.85f, 0.8f, 0.8f), glm::vec3(1.0f)};
    }
    return s;
}

// What cel.frag (or plain.frag) computes for a linear base colour (emissive 0, ambient only),
// from the style data CelStyle wrote.
glm::vec3 reference(const PatternCase& c, const render::ObjectData& o, glm::vec3 base) {
    const glm::vec3 base_encoded = srgb_encode(base);
    const glm::vec3 lit = srgb_encode(base * c.ambient);
    const float floor = o.style[0].y;
    if (c.model == "plain") {
        return lit;
    }
    if (c.model == "cel-rgb") {
        return cel_rgb(lit, base_encoded, c.shades, floor);
    }
    if (c.model == "cel-hsl") {
        return cel_hsl(lit, c.shades, floor);
    }
    const std::array<glm::vec4, 4> colors = {o.style[2], o.style[3], o.style[4], o.style[5]};
    const float intensity = band_intensity(glm::vec3(c.ambient));
    return glm::min(
        cel_bands(base_encoded, intensity, o.style[1], colors, static_cast<int>(o.style[0].z)),
        glm::vec3(1.0f));
}

// Distance of v to the nearest step of eq. 3 with n shades.
float step_distance(float v, int n) {
    const float x = v * static_cast<float>(n) + 0.5f;
    return std::abs(x - std::round(x)) / static_cast<float>(n);
}

// Whether every quantizer input of this base colour is clear of eq. 3's steps.
bool clear_of_steps(const PatternCase& c, glm::vec3 base) {
    const glm::vec3 lit = srgb_encode(base * c.ambient);
    if (c.model == "cel-rgb") {
        for (int i = 0; i < 3; ++i) {
            if (step_distance(lit[i], c.shades) < MARGIN) {
                return false;
            }
        }
        return true;
    }
    if (c.model == "cel-hsl") {
        const glm::vec3 hsl = rgb_to_hsl(lit);
        // S = C / (1 - |2L - 1|) amplifies float noise where that denominator is small.
        const float d = 1.0f - std::abs(2.0f * hsl.z - 1.0f);
        const bool grey = lit.r == lit.g && lit.g == lit.b;
        return step_distance(hsl.z, c.shades) >= MARGIN &&
               (grey || step_distance(hsl.y, c.shades) >= MARGIN / std::max(d, 1e-3f));
    }
    return true;
}

// The sweep, one linear base colour per cell: hue along x, saturation by tile, lightness down
// each tile (in encoded HSL); colours near a quantizer step are scaled or shifted a little.
std::vector<glm::vec3> make_pattern(const PatternCase& c, int& nudged) {
    std::vector<glm::vec3> cells(CELLS * CELLS);
    nudged = 0;
    const std::uint32_t tile_rows = CELLS / TILES;
    for (std::uint32_t y = 0; y < CELLS; ++y) {
        for (std::uint32_t x = 0; x < CELLS; ++x) {
            // Off-centre offsets, so that round values (which fall exactly on eq. 3's steps for
            // many n_s) are not hit systematically, and a per-column jitter of lightness and
            // saturation: with fixed S and L, HSL's max and min (hence L and S after lighting)
            // would not change along a row, and each row would test one (S, L) pair.
            const float fx = static_cast<float>(x);
            const float jitter_l = 0.8f * (std::fmod(fx * 0.618034f, 1.0f) - 0.5f);
            const float jitter_s = 0.6f * std::fmod(fx * 0.381966f + 0.17f, 1.0f);
            const std::uint32_t tile = y / tile_rows;
            const float h = (fx + 0.4631f) / CELLS;
            const float s = tile + 1 == TILES
                                ? 0.0f // the last tile stays grey
                                : 1.0f - (static_cast<float>(tile) + jitter_s) / (TILES - 1);
            const float l = (static_cast<float>(y % tile_rows) + 0.5717f + jitter_l) / tile_rows;
            const glm::vec3 want = srgb_decode(hsl_to_rgb({h, s, l}));
            glm::vec3 best = want;
            if (!clear_of_steps(c, want)) {
                ++nudged;
                bool found = false;
                // Scaling keeps greys grey; single-channel shifts resolve the rest.
                for (int k = 1; k <= 8 && !found; ++k) {
                    for (float sign : {1.0f, -1.0f}) {
                        const glm::vec3 t =
                            glm::clamp(want * (1.0f + sign * 0.002f * k), 0.0f, 1.0f);
                        if (!found && clear_of_steps(c, t)) {
                            best = t;
                            found = true;
                        }
                    }
                }
                for (int k = 1; k <= 8 && !found; ++k) {
                    for (int i = 0; i < 6 && !found; ++i) {
                        glm::vec3 t = want;
                        t[i % 3] =
                            glm::clamp(t[i % 3] + (i < 3 ? 1.0f : -1.0f) * 0.001f * k, 0.0f, 1.0f);
                        if (clear_of_steps(c, t)) {
                            best = t;
                            found = true;
                        }
                    }
                }
                EXPECT_TRUE(found)
                    << "no clear colour near " << want.r << "," << want.g << "," << want.b;
            }
            cells[y * CELLS + x] = best;
        }
    }
    return cells;
}

// A unit quad (0..1 in x and y, z = 0.5); each cell's model matrix moves it into clip space
// (view and projection are identity).
scene::MeshData unit_quad() {
    scene::MeshData m;
    m.name = "pattern cell";
    m.has_uv = true;
    const glm::vec3 n(0.0f, 0.0f, 1.0f);
    m.vertices = {{{0.0f, 0.0f, 0.5f}, n, n, {0.0f, 0.0f}},
                  {{1.0f, 0.0f, 0.5f}, n, n, {1.0f, 0.0f}},
                  {{1.0f, 1.0f, 0.5f}, n, n, {1.0f, 1.0f}},
                  {{0.0f, 1.0f, 0.5f}, n, n, {0.0f, 1.0f}}};
    m.indices = {0, 1, 2, 0, 2, 3};
    m.bounds_min = {0.0f, 0.0f, 0.5f};
    m.bounds_max = {1.0f, 1.0f, 0.5f};
    return m;
}

// One pixel per cell (for looking at the reference).
gpu::HostImage to_image(const std::vector<glm::vec3>& cells) {
    gpu::HostImage img{CELLS, CELLS, gpu::Format::RGBA8Unorm, {}};
    img.bytes.reserve(cells.size() * 4);
    for (const glm::vec3& p : cells) {
        const glm::ivec3 b = glm::ivec3(glm::round(glm::clamp(p, 0.0f, 1.0f) * 255.0f));
        img.bytes.insert(img.bytes.end(),
                         {static_cast<std::uint8_t>(b.r), static_cast<std::uint8_t>(b.g),
                          static_cast<std::uint8_t>(b.b), 255});
    }
    return img;
}

class CelPattern : public test::CelRenderTest, public ::testing::WithParamInterface<PatternCase> {};

TEST_P(CelPattern, EveryPixelMatchesTheCpuReferenceWithin2Of255) {
    const PatternCase c = GetParam();
    const test::CelLook style = style_of(c);
    int nudged = 0;
    const std::vector<glm::vec3> cells = make_pattern(c, nudged);
    EXPECT_LT(nudged, static_cast<int>(CELLS * CELLS / 20)) << "the pattern is mostly unchanged";

    auto mesh = m_renderer->add_mesh(unit_quad());
    ASSERT_TRUE(mesh) << mesh.error().message;
    ASSERT_TRUE(m_renderer->finish_uploads());
    render::DrawList draws;
    const float step = 2.0f / CELLS; // one cell in clip space
    for (std::uint32_t y = 0; y < CELLS; ++y) {
        for (std::uint32_t x = 0; x < CELLS; ++x) {
            const glm::vec3 origin(-1.0f + step * static_cast<float>(x),
                                   -1.0f + step * static_cast<float>(y), 0.0f);
            const glm::mat4 model =
                glm::scale(glm::translate(glm::mat4(1.0f), origin), glm::vec3(step, step, 1.0f));
            add_draw(draws, style, *mesh, m_renderer->default_material(), y * CELLS + x + 1,
                     glm::vec4(cells[y * CELLS + x], c.alpha), model, 0, render::KEY_DOUBLE_SIDED);
        }
    }
    const render::GpuLight lights[] = {test::ambient_only_light(c.ambient)};
    render::RenderView view; // identity: the cells are placed in clip space
    const test::SceneFrame frame = render(draws, view, lights, {SIZE, SIZE});
    ASSERT_EQ(frame.color.bytes.size(), std::size_t{SIZE} * SIZE * 4);

    std::vector<glm::vec3> expected(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
        expected[i] = reference(c, draws.objects[i], cells[i]);
    }
    // Opaque cel-rgb and cel-hsl draws pass their dark floor in the base colour's alpha
    // (render::SPEC_STYLE_IN_ALPHA) and write alpha 1, whatever the material's alpha.
    const bool opaque_alpha = c.model == "cel-rgb" || c.model == "cel-hsl";
    int alpha_failures = 0;
    float worst = 0.0f;
    int failures = 0;
    std::ostringstream first;
    for (std::uint32_t y = 0; y < SIZE; ++y) {
        for (std::uint32_t x = 0; x < SIZE; ++x) {
            const std::uint32_t cell = (y / BLOCK) * CELLS + x / BLOCK;
            ASSERT_EQ(frame.object(x, y), cell + 1) << "cell of pixel " << x << ", " << y;
            const glm::vec3 ref = expected[cell];
            const glm::u8vec4 got = frame.rgba(x, y);
            alpha_failures += opaque_alpha && got.a != 255 ? 1 : 0;
            float diff = 0.0f;
            for (int i = 0; i < 3; ++i) {
                diff = std::max(diff, std::abs(static_cast<float>(got[i]) - ref[i] * 255.0f));
            }
            worst = std::max(worst, diff);
            if (diff > TOLERANCE && failures++ < 5) {
                const glm::vec3 b = cells[cell];
                first << "\n  (" << x << ", " << y << ") base " << b.r << "," << b.g << "," << b.b
                      << " want " << ref.r * 255 << "," << ref.g * 255 << "," << ref.b * 255
                      << " got " << int(got.r) << "," << int(got.g) << "," << int(got.b);
            }
        }
    }
    RecordProperty("max_diff_255", std::to_string(worst));
    RecordProperty("nudged_colours", std::to_string(nudged));
    std::printf("[ %s ] %u pixels, %u colours: max |GPU - CPU| = %.3f / 255; %d colours moved "
                "off a step\n",
                c.name, SIZE * SIZE, CELLS * CELLS, worst, nudged);
    EXPECT_EQ(alpha_failures, 0) << "pixels of an opaque draw with alpha below 1";
    EXPECT_EQ(failures, 0) << failures << " pixels differ by more than " << TOLERANCE
                           << "/255 (max " << worst << "):" << first.str();
    test::save_test_image(frame.color, std::string("pattern_") + c.name);
    test::save_test_image(to_image(expected), std::string("pattern_") + c.name + "_cpu");
}

INSTANTIATE_TEST_SUITE_P(
    Models, CelPattern,
    ::testing::Values(PatternCase{"plain_lit", "plain", 4, 1.0f},
                      PatternCase{"rgb_n4_lit", "cel-rgb", 4, 1.0f},
                      PatternCase{"rgb_n4_dim", "cel-rgb", 4, 0.25f},
                      PatternCase{"rgb_n2_lit", "cel-rgb", 2, 1.0f},
                      PatternCase{"rgb_n7_mid", "cel-rgb", 7, 0.6f},
                      PatternCase{"rgb_n16_lit", "cel-rgb", 16, 1.0f},
                      PatternCase{"rgb_n3_dark_floor", "cel-rgb", 3, 0.05f},
                      PatternCase{"rgb_n3_floor_035", "cel-rgb", 3, 0.05f, 0.35f},
                      PatternCase{"rgb_n3_floor_035_alpha", "cel-rgb", 3, 0.05f, 0.35f, 0.4f},
                      PatternCase{"hsl_n4_lit", "cel-hsl", 4, 1.0f},
                      PatternCase{"hsl_n4_dim", "cel-hsl", 4, 0.25f},
                      PatternCase{"hsl_n2_lit", "cel-hsl", 2, 1.0f},
                      PatternCase{"hsl_n7_mid", "cel-hsl", 7, 0.6f},
                      PatternCase{"hsl_n16_lit", "cel-hsl", 16, 1.0f},
                      PatternCase{"hsl_n3_dark_floor", "cel-hsl", 3, 0.05f},
                      PatternCase{"hsl_n3_floor_035", "cel-hsl", 3, 0.05f, 0.35f},
                      PatternCase{"hsl_n3_floor_035_alpha", "cel-hsl", 3, 0.05f, 0.35f, 0.4f},
                      PatternCase{"bands_band0", "cel-bands", 4, 0.02f},
                      PatternCase{"bands_band1", "cel-bands", 4, 0.2f},
                      PatternCase{"bands_band2", "cel-bands", 4, 0.5f},
                      PatternCase{"bands_band3", "cel-bands", 4, 1.0f}),
    [](const ::testing::TestParamInfo<PatternCase>& p) { return std::string(p.param.name); });

TEST(CelPatternSetup, BandIntensitiesAreClearOfThresholds) {
    // The band cases above pick one band each; make sure float noise cannot change it.
    const glm::vec4 t(0.3f, 0.6f, 0.85f, 1.0f);
    const float ambients[] = {0.02f, 0.2f, 0.5f, 1.0f};
    for (int band = 0; band < 4; ++band) {
        const float i = band_intensity(glm::vec3(ambients[band]));
        EXPECT_EQ(band_index(i, t, 4), band);
        for (int k = 0; k < 3; ++k) {
            EXPECT_GT(std::abs(i - t[k]), 0.01f);
        }
    }
}

} // namespace
