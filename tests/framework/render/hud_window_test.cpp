// The HUD in window frames (run under Xvfb by scripts/test): a swapchain (usually an sRGB
// format) with the HUD and the profiler on for 60 frames, validation on, nothing compiled mid-run.
#include <ink/gpu/vulkan/context.hpp>
#include <ink/render/camera.hpp>
#include <ink/render/frame_profiler.hpp>
#include <ink/render/hud.hpp>
#include <ink/test/window_scene.hpp>
#include <ink/timing/clock.hpp>

#include <gtest/gtest.h>

namespace {

using namespace ink;

TEST(HudWindow, DrawsInSwapchainFramesWithoutValidationMessages) {
    if (!platform::display_available()) {
        GTEST_SKIP() << "no display (scripts/test runs window tests under Xvfb)";
    }
    const auto before = gpu::Context::process_validation_counts().total();
    {
        auto created = test::WindowScene::create({"inkwell hud test", 1280, 720, false, true}, {});
        ASSERT_TRUE(created) << created.error().message;
        test::WindowScene& ws = **created;
        platform::Window& win = *ws.window;
        gpu::Device& gpu = *ws.device;
        gpu::SwapchainPresenter& presenter = *ws.presenter;
        render::Renderer& renderer = *ws.renderer;
        const scene::MeshData& mesh = ws.mesh;
        const render::DrawList& draws = ws.draws;

        auto hud = render::Hud::create(gpu);
        ASSERT_TRUE(hud) << hud.error().message;
        ASSERT_TRUE((*hud)->prepare(presenter.format()));
        (*hud)->set_styles({"plain"});
        renderer.set_overlay((*hud)->overlay());
        timing::SteadyClock clock;
        render::FrameProfiler profiler(clock, gpu.info(), renderer.pass_names());

        std::uint64_t pipelines = 0;
        int drawn = 0;
        for (int i = 0; drawn < 60; ++i) {
            ASSERT_LT(i, 600) << "the window never gave 60 frames";
            win.poll();
            auto cmd = gpu.begin_frame();
            ASSERT_TRUE(cmd) << cmd.error().message;
            profiler.begin_frame(gpu);
            (*hud)->update(profiler);
            auto target = presenter.acquire();
            ASSERT_TRUE(target) << target.error().message;
            if (!*target) {
                gpu.abandon_frame();
                profiler.end_frame();
                continue;
            }
            const gpu::Extent e = (*target)->extent;
            render::FrameScene input;
            input.draws = draws;
            input.view = render::frame_bounds(mesh.bounds_min, mesh.bounds_max,
                                              float(e.width) / float(e.height));
            ASSERT_TRUE(renderer.plan_frame(input));
            ASSERT_TRUE(renderer.record(**cmd, input, (*target)->image));
            profiler.frame_recorded(renderer, **cmd);
            ASSERT_TRUE(presenter.present());
            profiler.end_frame();
            if (drawn++ == 0) {
                pipelines = gpu.pipelines_created();
            }
            EXPECT_EQ((*hud)->own_commands().draws, 2u); // panel background + text
        }
        EXPECT_EQ(gpu.pipelines_created(), pipelines) << "no pipeline compiled mid-run";
        EXPECT_GT((*hud)->panel().width, 0.0f);
        EXPECT_GE(profiler.cpu().frames(), 60u);
        hud->reset();
    }
    EXPECT_EQ(gpu::Context::process_validation_counts().total(), before)
        << "validation messages during the HUD window test (see log)";
}

} // namespace
