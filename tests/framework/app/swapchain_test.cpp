// The swapchain under abuse (run under Xvfb by scripts/test; openbox for iconify): the windowed
// App with the HUD on and validation on takes 200 scripted resizes down to 1x1, 20 minimise /
// restore cycles and a window close in the middle of a frame - no validation message, no crash,
// and the HUD's figures agree with the frames that ran.
#include <ink/app/app.hpp>
#include <ink/app/level.hpp>
#include <ink/gpu/vulkan/context.hpp>
#include <ink/platform/window.hpp>
#include <ink/render/hud.hpp>
#include <ink/styles/builtin.hpp>
#include <ink/test/window_manager.hpp>

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>

namespace {

using namespace ink;

// The HUD line that starts with `prefix`, or "".
std::string hud_line(const render::Hud& hud, const std::string& prefix) {
    for (const render::HudLine& line : hud.lines()) {
        if (line.text.rfind(prefix, 0) == 0) {
            return line.text;
        }
    }
    return {};
}

// The HUD's figures match what the App did in its last frames.
void expect_hud_right(app::App& app, const std::string& when) {
    const render::HudFigures f = render::hud_figures(app.profiler());
    ASSERT_GT(f.frames, 0u) << when;
    EXPECT_TRUE(std::isfinite(f.fps) && f.fps > 0.0) << when;
    EXPECT_TRUE(std::isfinite(f.mean_ms) && f.mean_ms >= 0.0) << when;
    EXPECT_TRUE(std::isfinite(f.p99_ms) && f.p99_ms > 0.0) << when;
    EXPECT_LE(f.frames, timing::DEFAULT_WINDOW) << when;
    if (f.gpu_frame) {
        // GPU times are two frames late, never from the future or from long ago.
        EXPECT_LE(*f.gpu_latency, 2u * gpu::FRAMES_IN_FLIGHT) << when;
        EXPECT_LT(*f.gpu_frame, *app.profiler().current_serial()) << when;
        for (const render::HudPass& p : f.passes) {
            EXPECT_FALSE(p.last_ms < 0.0) << when << ": " << p.name;
        }
    }
    // The draw counter (of the frame before: the HUD text is laid out before this frame's
    // counters exist) is the scene's draws, the composite and the HUD's own share.
    ASSERT_TRUE(f.commands_frame) << when;
    const std::string draws = hud_line(*app.hud(), "draws");
    unsigned total = 0;
    unsigned hud = 0;
    ASSERT_EQ(std::sscanf(draws.c_str(), "draws %u (hud %u)", &total, &hud), 2)
        << when << ": '" << draws << "'";
    EXPECT_EQ(total, app.renderer().scene_stats().draws + 1 + hud)
        << when << ": HUD says '" << draws << "'";
    EXPECT_LE(hud, 2u) << when;
}

TEST(Swapchain, ResizesMinimisesAndACloseMidFrame) {
    if (!platform::display_available()) {
        GTEST_SKIP() << "no display (scripts/test runs window tests under Xvfb)";
    }
    test::WindowManager wm;
    const auto before = gpu::Context::process_validation_counts().total();
    {
        app::AppOptions options;
        options.title = "inkwell swapchain test";
        options.windowed = true;
        options.size = {320, 240};
        options.validate = true;
        options.vsync = false;
        options.hud = true;
        options.pipeline_cache = "none";
        auto created = app::App::create(options);
        ASSERT_TRUE(created) << created.error().message;
        app::App& app = **created;
        app.add_plugin(styles::BuiltinStyles{});
        const std::filesystem::path scene =
            std::filesystem::path(INK_SOURCE_DIR) / "assets/scenes/style-mix.gltf";
        auto level = app::load_scene_file(app, scene);
        ASSERT_TRUE(level) << level.error().message;
        // A close request from inside a frame (the Update phase), as a game's quit key does.
        int close_at = -1;
        int frame_number = 0;
        app.schedule().add_system(ecs::Stage::Update, "close_mid_frame", [&](ecs::World&) {
            if (++frame_number == close_at) {
                app.window()->request_close();
            }
        });
        ASSERT_TRUE(app.prepare());
        platform::Window& win = *app.window();

        gpu::Extent smallest{UINT32_MAX, 1};
        // Frames until the swapchain matches the window (or `limit` frames).
        auto settle = [&](int limit) {
            for (int i = 0; i < limit; ++i) {
                auto more = app.frame();
                if (!more) {
                    ADD_FAILURE() << more.error().message;
                    return false;
                }
                const gpu::Extent want{win.framebuffer_width(), win.framebuffer_height()};
                const gpu::Extent got = app.presenter().extent();
                if (got.width > 0 && got.width * got.height < smallest.width * smallest.height) {
                    smallest = got;
                }
                if (!win.minimized() && got == want && i >= 2) {
                    return true;
                }
                std::this_thread::sleep_for(std::chrono::milliseconds(2));
            }
            return false;
        };
        ASSERT_TRUE(settle(100));
        expect_hud_right(app, "first frames");

        const std::array<gpu::Extent, 10> sizes = {{{1, 1},
                                                    {2, 1},
                                                    {1, 3},
                                                    {640, 360},
                                                    {33, 17},
                                                    {320, 240},
                                                    {5, 400},
                                                    {400, 5},
                                                    {97, 61},
                                                    {1, 1}}};
        int unsettled = 0;
        for (int i = 0; i < 200; ++i) {
            const gpu::Extent s = sizes[static_cast<std::size_t>(i) % sizes.size()];
            win.set_size(s.width, s.height);
            unsettled += settle(60) ? 0 : 1;
            if (HasFailure()) {
                return;
            }
        }
        EXPECT_LE(unsettled, 2) << "resizes after which the swapchain never matched the window";
        const auto* swapchain = dynamic_cast<const gpu::SwapchainPresenter*>(&app.presenter());
        ASSERT_NE(swapchain, nullptr);
        std::printf("swapchain: %u creations over 200 resizes, smallest %ux%u, %d unsettled\n",
                    swapchain->generation(), smallest.width, smallest.height, unsettled);
        EXPECT_GE(swapchain->generation(), 100u) << "the resizes reached the swapchain";
        EXPECT_LE(smallest.width * smallest.height, 4u) << "down to (about) 1x1";
        win.set_size(320, 240);
        ASSERT_TRUE(settle(100));
        expect_hud_right(app, "after 200 resizes");

        int cycles_seen = 0;
        for (int c = 0; c < 20; ++c) {
            win.minimize();
            bool saw_minimised = false;
            for (int i = 0; i < 20; ++i) {
                ASSERT_TRUE(app.frame());
                saw_minimised = saw_minimised || win.minimized();
            }
            cycles_seen += saw_minimised ? 1 : 0;
            win.restore();
            ASSERT_TRUE(settle(200)) << "the window did not come back after restore " << c;
        }
        if (wm.running()) {
            EXPECT_EQ(cycles_seen, 20) << "the window manager iconified the window each time";
        }
        expect_hud_right(app, "after 20 minimise/restore cycles");

        close_at = frame_number + 3;
        bool closed = false;
        for (int i = 0; i < 10 && !closed; ++i) {
            auto more = app.frame();
            ASSERT_TRUE(more) << more.error().message;
            closed = !*more;
        }
        EXPECT_TRUE(closed) << "frame() reports the close requested during the frame";
        EXPECT_FALSE(app.device().lost());
    } // the App tears down right after the closing frame, frames still in flight
    EXPECT_EQ(gpu::Context::process_validation_counts().total(), before)
        << "validation messages during the swapchain test (see log)";
}

} // namespace
