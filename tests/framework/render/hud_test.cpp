// The HUD on lavapipe with validation on: it changes the frame only inside its panel, draws
// legible text, compiles nothing mid-run, looks the same on sRGB outputs, and a 1280x720
// screenshot with live figures is written for a person to look at.
#include "hud_figures.hpp"
#include "render_fixture.hpp"

#include <ink/timing/clock.hpp>
#include <ink/tools/image_file.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace {

using namespace ink;

using Hud = test::RenderTest;

struct Diff {
    std::size_t pixels = 0;
    std::uint32_t x0 = UINT32_MAX, y0 = UINT32_MAX, x1 = 0, y1 = 0; // inclusive bounds
};

Diff diff(const gpu::HostImage& a, const gpu::HostImage& b) {
    Diff d;
    for (std::uint32_t y = 0; y < a.height; ++y) {
        for (std::uint32_t x = 0; x < a.width; ++x) {
            const std::size_t i = (std::size_t{y} * a.width + x) * 4;
            if (!std::equal(&a.bytes[i], &a.bytes[i] + 4, &b.bytes[i])) {
                ++d.pixels;
                d.x0 = std::min(d.x0, x);
                d.y0 = std::min(d.y0, y);
                d.x1 = std::max(d.x1, x);
                d.y1 = std::max(d.y1, y);
            }
        }
    }
    return d;
}

// Pixels inside the rectangle brighter than `level` in every channel (the HUD's light text on
// its dark panel).
std::size_t bright_pixels(const gpu::HostImage& img, const render::HudRect& r, int level) {
    std::size_t n = 0;
    for (auto y = std::uint32_t(r.y); y < std::uint32_t(r.y + r.height); ++y) {
        for (auto x = std::uint32_t(r.x); x < std::uint32_t(r.x + r.width); ++x) {
            const std::uint8_t* p = &img.bytes[(std::size_t{y} * img.width + x) * 4];
            n += (p[0] > level && p[1] > level && p[2] > level) ? 1 : 0;
        }
    }
    return n;
}

TEST_F(Hud, ChangesPixelsOnlyInsideItsPanel) {
    gpu::OffscreenPresenter presenter(device(), {1280, 720});
    make_hud(presenter.format());
    m_hud->set_figures(test::known_hud_figures());
    auto without = frame(presenter, nullptr, true);
    m_renderer->set_overlay(m_hud->overlay());
    auto with = frame(presenter, nullptr, true);
    ASSERT_TRUE(without && with);

    const render::HudRect& panel = m_hud->panel();
    ASSERT_GT(panel.width, 100.0f);
    ASSERT_GT(panel.height, 100.0f);
    EXPECT_LT(panel.width, 640.0f) << "a top-left panel, not a full-screen one";
    EXPECT_LT(panel.height, 400.0f);
    const Diff d = diff(*without, *with);
    const double area = double(panel.width) * double(panel.height);
    // The translucent panel darkens every pixel it covers except its rounded corners.
    EXPECT_GT(double(d.pixels), 0.9 * area);
    EXPECT_LE(double(d.pixels), area);
    EXPECT_GE(d.x0, std::uint32_t(std::floor(panel.x)));
    EXPECT_GE(d.y0, std::uint32_t(std::floor(panel.y)));
    EXPECT_LT(d.x1, std::uint32_t(std::ceil(panel.x + panel.width)));
    EXPECT_LT(d.y1, std::uint32_t(std::ceil(panel.y + panel.height)));
    EXPECT_GT(bright_pixels(*with, panel, 180), 1000u) << "light text on the panel";
    // One window with one texture: its background and its (clipped) text.
    EXPECT_EQ(m_hud->own_commands().draws, 2u);
    EXPECT_EQ(m_hud->own_commands().pipeline_binds, 1u);
    EXPECT_EQ(m_hud->own_commands().descriptor_binds, 1u);
}

TEST_F(Hud, DisabledHudLeavesTheFrameAloneAndCompilesNothingMidRun) {
    gpu::OffscreenPresenter presenter(device(), {320, 180});
    make_hud(presenter.format());
    render::HudFigures f = test::known_hud_figures();
    m_hud->set_figures(f);
    auto plain = frame(presenter, nullptr, true);
    const std::uint64_t pipelines = device().pipelines_created();
    m_renderer->set_overlay(m_hud->overlay());
    m_hud->toggle();
    EXPECT_FALSE(m_hud->enabled);
    auto disabled = frame(presenter, nullptr, true);
    ASSERT_TRUE(plain && disabled);
    EXPECT_EQ(diff(*plain, *disabled).pixels, 0u);
    EXPECT_EQ(m_hud->own_commands().draws, 0u);

    m_hud->toggle();
    // Growing text grows the per-slot buffers mid-run (old ones destroyed deferred): frames in
    // flight keep drawing from theirs without a validation message.
    for (int i = 0; i < 8; ++i) {
        f.styles.assign(std::size_t(1 + 4 * i), "a-style-with-a-long-name");
        m_hud->set_figures(f);
        frame(presenter, nullptr, i == 7);
    }
    EXPECT_EQ(m_hud->own_commands().draws, 2u);
    EXPECT_EQ(device().pipelines_created(), pipelines) << "prepare() made every HUD pipeline";
}

std::vector<render::HudLine> app_lines() {
    using K = render::HudLineKind;
    return {{"crate (cel-rgb)", K::Heading},
            {"> shades      4", K::Selected},
            {"  dark floor  0.12", K::Normal},
            {"F1: close", K::Unavailable}};
}

bool inside(const render::HudRect& r, std::uint32_t x, std::uint32_t y) {
    return float(x) >= std::floor(r.x) && float(x) < std::ceil(r.x + r.width) &&
           float(y) >= std::floor(r.y) && float(y) < std::ceil(r.y + r.height);
}

TEST_F(Hud, AnAppPanelTopRightAndACrosshairDrawWithTheStatisticsHidden) {
    gpu::OffscreenPresenter presenter(device(), {1280, 720});
    make_hud(presenter.format());
    m_hud->set_figures(test::known_hud_figures());
    auto without = frame(presenter, nullptr, true);
    m_renderer->set_overlay(m_hud->overlay());
    m_hud->enabled = false;
    m_hud->set_panel(app_lines());
    m_hud->crosshair = true;
    auto with = frame(presenter, nullptr, true);
    ASSERT_TRUE(without && with);

    EXPECT_EQ(m_hud->panel().width, 0.0f) << "the statistics stay hidden";
    const render::HudRect& p = m_hud->app_panel();
    EXPECT_NEAR(p.x + p.width, 1280.0f - 10.0f, 1.0f) << "against the right margin";
    EXPECT_NEAR(p.y, 10.0f, 1.0f);
    EXPECT_GT(p.width, 100.0f);
    EXPECT_LT(p.width, 640.0f);
    EXPECT_GT(bright_pixels(*with, p, 180), 200u) << "its text";
    // Every changed pixel is on the panel or on the cross at the centre.
    const float arm = 6.0f * 1.5f + 3.0f; // HudOptions::font_scale 1.5, and the stroke
    std::size_t panel = 0;
    std::size_t cross = 0;
    std::size_t elsewhere = 0;
    for (std::uint32_t y = 0; y < with->height; ++y) {
        for (std::uint32_t x = 0; x < with->width; ++x) {
            const std::size_t i = (std::size_t{y} * with->width + x) * 4;
            if (std::equal(&with->bytes[i], &with->bytes[i] + 4, &without->bytes[i])) {
                continue;
            }
            if (inside(p, x, y)) {
                ++panel;
            } else if (std::abs(float(x) - 640.0f) <= arm && std::abs(float(y) - 360.0f) <= arm) {
                ++cross;
            } else {
                ++elsewhere;
            }
        }
    }
    EXPECT_GT(double(panel), 0.9 * double(p.width) * double(p.height));
    EXPECT_GT(cross, 40u) << "two strokes through the centre";
    EXPECT_EQ(elsewhere, 0u);

    // Without lines and cross, nothing at all.
    m_hud->set_panel({});
    m_hud->crosshair = false;
    auto none = frame(presenter, nullptr, true);
    ASSERT_TRUE(none);
    EXPECT_EQ(diff(*none, *without).pixels, 0u);
    EXPECT_EQ(m_hud->own_commands().draws, 0u);
}

TEST_F(Hud, TheAppPanelNeverCoversTheStatistics) {
    for (const gpu::Extent size : {gpu::Extent{1920, 1080}, gpu::Extent{640, 480}}) {
        gpu::OffscreenPresenter presenter(device(), size);
        make_hud(presenter.format());
        m_hud->set_figures(test::known_hud_figures());
        m_hud->set_panel(app_lines());
        m_renderer->set_overlay(m_hud->overlay());
        ASSERT_TRUE(frame(presenter, nullptr, true));
        const render::HudRect& a = m_hud->panel();
        const render::HudRect& b = m_hud->app_panel();
        ASSERT_GT(a.width, 0.0f);
        ASSERT_GT(b.width, 0.0f);
        const bool apart = a.x + a.width <= b.x || b.y >= a.y + a.height;
        EXPECT_TRUE(apart) << size.width << "x" << size.height << ": side by side or below";
        EXPECT_NEAR(b.x + b.width, float(size.width) - 10.0f, 1.0f);
        m_renderer->set_overlay(nullptr);
    }
}

TEST_F(Hud, PanelLooksTheSameOnSrgbOutputs) {
    gpu::OffscreenPresenter unorm(device(), {640, 360}, gpu::Format::RGBA8Unorm);
    gpu::OffscreenPresenter srgb(device(), {640, 360}, gpu::Format::RGBA8Srgb);
    make_hud(unorm.format());
    ASSERT_TRUE(m_hud->prepare(srgb.format()));
    EXPECT_EQ(m_hud->prepared_formats(), 2u);
    m_hud->set_figures(test::known_hud_figures());
    m_renderer->set_overlay(m_hud->overlay());
    auto a = frame(unorm, nullptr, true);
    auto b = frame(srgb, nullptr, true);
    ASSERT_TRUE(a && b);
    const render::HudRect& p = m_hud->panel();
    // A background pixel in the top padding, clear of the rounded corner, over white paper.
    const auto x = std::uint32_t(p.x + 20);
    const auto y = std::uint32_t(p.y + 2);
    const std::size_t i = (std::size_t{y} * a->width + x) * 4;
    std::printf("panel over white: unorm %d %d %d, srgb %d %d %d\n", a->bytes[i], a->bytes[i + 1],
                a->bytes[i + 2], b->bytes[i], b->bytes[i + 1], b->bytes[i + 2]);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(int(a->bytes[i + c]), int(b->bytes[i + c]), 8) << "channel " << c;
        EXPECT_LT(int(b->bytes[i + c]), 110) << "the panel is dark on sRGB outputs too";
    }
}

TEST_F(Hud, Screenshot1280x720WithLiveFigures) {
    gpu::OffscreenPresenter presenter(device(), {1280, 720});
    timing::SteadyClock clock;
    render::FrameProfiler profiler(clock, device().info(), m_renderer->pass_names());
    render::HudOptions options;
    make_hud(presenter.format(), options);
    m_hud->set_styles({"plain"});
    m_renderer->set_overlay(m_hud->overlay());
    std::optional<gpu::HostImage> image;
    std::uint64_t pipelines = 0;
    constexpr int FRAMES = 120; // enough for p99 to be more than the first (slowest) frame
    for (int i = 0; i < FRAMES; ++i) {
        image = frame(presenter, &profiler, i == FRAMES - 1);
        if (i == 0) {
            pipelines = device().pipelines_created(); // the renderer's composite is made lazily
        }
    }
    ASSERT_TRUE(image);
    EXPECT_EQ(device().pipelines_created(), pipelines);

    // What the screenshot shows: the lines of the last frame (printed for the reader to compare).
    bool gpu_line = false;
    for (const render::HudLine& line : m_hud->lines()) {
        std::printf("HUD | %s\n", line.text.c_str());
        gpu_line = gpu_line || line.text.rfind("GPU ms ", 0) == 0;
        if (device().info().timestamps) {
            EXPECT_EQ(line.text.find("n/a"), std::string::npos) << line.text;
        }
    }
    EXPECT_TRUE(gpu_line);
    EXPECT_EQ(m_hud->lines().front().text, device().info().name);
    std::printf("profiler | %s\n", profiler.to_json()["cpu"]["window"].dump().c_str());
    EXPECT_GT(bright_pixels(*image, m_hud->panel(), 180), 1000u);

    const char* dir = std::getenv("INK_HUD_SCREENSHOT_DIR");
    const std::filesystem::path out =
        std::filesystem::path(dir != nullptr ? dir : std::filesystem::temp_directory_path()) /
        "inkwell-hud-1280x720.png";
    auto written = tools::write_image_file(out, *image);
    ASSERT_TRUE(written) << written.error().message;
    std::printf("screenshot | %s\n", out.c_str());
}

} // namespace
