// Window test (run under Xvfb by scripts/test): a real GLFW window with a swapchain renders 60
// frames, is resized to 640x360, minimised and restored, renders 60 more, with validation on.
#include <ink/gpu/vulkan/context.hpp>
#include <ink/render/camera.hpp>
#include <ink/test/window_manager.hpp>
#include <ink/test/window_scene.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace {

using namespace ink;

struct Frames {
    int drawn = 0;
    int skipped = 0;
};

TEST(Window, RendersResizesMinimisesAndRestoresWithoutValidationMessages) {
    if (!platform::display_available()) {
        GTEST_SKIP() << "no display (scripts/test runs window tests under Xvfb)";
    }
    test::WindowManager wm;
    const auto before = gpu::Context::process_validation_counts().total();
    {
        render::ObjectData object;
        object.base_color = {0.8f, 0.4f, 0.2f, 1.0f};
        object.ids = {1u, 0u, 0u, 0u};
        auto created =
            test::WindowScene::create({"inkwell window test", 1280, 720, true, true}, object);
        ASSERT_TRUE(created) << created.error().message;
        test::WindowScene& ws = **created;
        platform::Window& win = *ws.window;
        gpu::Device& gpu = *ws.device;
        gpu::SwapchainPresenter& presenter = *ws.presenter;
        render::Renderer& renderer = *ws.renderer;
        render::StyleLibrary& styles = ws.styles;
        const scene::MeshData& mesh = ws.mesh;
        const render::DrawList& draws = ws.draws;
        const render::DrawItem& item = ws.item;
        render::GpuLight light;
        light.position = {-3.0f, 4.0f, 5.0f, 1.0f};
        light.diffuse = {1.0f, 1.0f, 1.0f, 10000.0f};

        auto frame = [&](Frames& count) {
            win.poll();
            auto cmd = gpu.begin_frame();
            ASSERT_TRUE(cmd) << cmd.error().message;
            auto target = presenter.acquire();
            ASSERT_TRUE(target) << target.error().message;
            if (!*target || win.minimized()) {
                if (*target) {
                    // Acquired just before minimising: present a plain frame to release it.
                    render::FrameScene input;
                    input.draws = draws;
                    input.view = render::frame_bounds(mesh.bounds_min, mesh.bounds_max, 1.0f);
                    ASSERT_TRUE(renderer.plan_frame(input));
                    ASSERT_TRUE(renderer.record(**cmd, input, (*target)->image));
                    ASSERT_TRUE(presenter.present());
                } else {
                    gpu.abandon_frame();
                }
                ++count.skipped;
                return;
            }
            const gpu::Extent e = (*target)->extent;
            render::FrameScene input;
            input.draws = draws;
            input.lights = {light};
            input.view =
                render::frame_bounds(mesh.bounds_min, mesh.bounds_max,
                                     static_cast<float>(e.width) / static_cast<float>(e.height));
            ASSERT_TRUE(renderer.plan_frame(input));
            ASSERT_TRUE(renderer.record(**cmd, input, (*target)->image));
            auto presented = presenter.present();
            ASSERT_TRUE(presented) << presented.error().message;
            ++count.drawn;
        };

        Frames first;
        while (first.drawn < 60) {
            frame(first);
            ASSERT_LT(first.skipped, 100);
        }
        EXPECT_EQ(presenter.extent(), (gpu::Extent{1280, 720}));

        const auto generation = presenter.generation();
        win.set_size(640, 360);
        for (int i = 0; i < 200 && presenter.extent() != gpu::Extent{640, 360}; ++i) {
            Frames resize;
            frame(resize);
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        EXPECT_EQ(presenter.extent(), (gpu::Extent{640, 360}));
        EXPECT_GT(presenter.generation(), generation) << "swapchain recreated on resize";

        win.minimize();
        Frames minimised;
        for (int i = 0; i < 30; ++i) {
            frame(minimised);
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        if (wm.running()) {
            EXPECT_GT(minimised.skipped, 0) << "frames are skipped while minimised";
        }
        win.restore();
        Frames second;
        for (int i = 0; second.drawn < 60; ++i) {
            frame(second);
            ASSERT_LT(i, 1000) << "window did not come back after restore";
        }
        EXPECT_EQ(styles.pipeline(gpu, item.key).ok(), true);
    }
    EXPECT_EQ(gpu::Context::process_validation_counts().total(), before)
        << "validation messages during the window test (see log)";
}

} // namespace
