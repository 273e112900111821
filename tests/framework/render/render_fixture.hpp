#pragma once
// A validated device with a renderer and one lit torus, and a helper that runs one frame the way
// an app does (profiler, HUD, renderer, presenter), for the HUD and GPU timing tests.

#include <ink/gpu/presenter.hpp>
#include <ink/render/camera.hpp>
#include <ink/render/frame_profiler.hpp>
#include <ink/render/hud.hpp>
#include <ink/render/procedural.hpp>
#include <ink/render/renderer.hpp>
#include <ink/styles/builtin.hpp>
#include <ink/test/gpu_fixture.hpp>

#include <gtest/gtest.h>

#include <memory>
#include <optional>

namespace ink::test {

/// GpuTest plus a Renderer drawing a torus with the plain style, its pipeline made at load.
class RenderTest : public GpuTest {
  protected:
    void SetUp() override {
        GpuTest::SetUp();
        if (IsSkipped()) {
            return;
        }
        ASSERT_TRUE(styles::add_builtin_styles(m_styles));
        m_renderer = std::make_unique<render::Renderer>(device(), m_styles);
        m_mesh = render::make_torus();
        auto mesh = m_renderer->add_mesh(m_mesh);
        ASSERT_TRUE(mesh) << mesh.error().message;
        ASSERT_TRUE(m_renderer->finish_uploads());
        render::ObjectData object;
        object.base_color = {0.85f, 0.32f, 0.22f, 1.0f};
        object.ids = {1u, 0u, 0u, 0u};
        render::DrawItem item;
        item.mesh = *mesh;
        item.material = m_renderer->default_material();
        item.object = m_frame.draws.add_object(object);
        m_frame.draws.items.push_back(item);
        m_light.position = {-3.0f, 4.0f, 5.0f, 1.0f};
        m_light.diffuse = {0.95f, 0.92f, 0.85f, 10000.0f};
        m_light.ambient = {0.05f, 0.05f, 0.06f, 1.0f};
        const render::PipelineKey keys[] = {item.key};
        ASSERT_TRUE(m_styles.prewarm(device(), keys));
        m_styles.freeze();
        m_frame.lights = {m_light};
    }
    void TearDown() override {
        m_hud.reset(); // GPU objects go before the device the fixture checks at teardown
        m_renderer.reset();
        GpuTest::TearDown();
    }

    /// Creates m_hud and its pipeline for `format`.
    void make_hud(gpu::Format format, const render::HudOptions& options = {}) {
        auto hud = render::Hud::create(device(), options);
        ASSERT_TRUE(hud) << hud.error().message;
        m_hud = std::move(*hud);
        ASSERT_TRUE(m_hud->prepare(format));
    }

    /// One frame as an app records it; the profiler and HUD are optional. With `readback` it
    /// waits for the GPU and returns the frame's pixels.
    std::optional<gpu::HostImage> frame(gpu::OffscreenPresenter& presenter,
                                        render::FrameProfiler* profiler, bool readback = false) {
        auto cmd = device().begin_frame();
        EXPECT_TRUE(cmd) << cmd.error().message;
        if (!cmd) {
            return std::nullopt;
        }
        if (profiler != nullptr) {
            profiler->begin_frame(device());
            if (m_hud) {
                m_hud->update(*profiler);
            }
        }
        auto target = presenter.acquire();
        const gpu::Extent e = presenter.extent();
        m_frame.view = render::frame_bounds(m_mesh.bounds_min, m_mesh.bounds_max,
                                            float(e.width) / float(e.height));
        auto planned = m_renderer->plan_frame(m_frame);
        EXPECT_TRUE(planned) << planned.error().message;
        auto recorded = m_renderer->record(**cmd, m_frame, (*target)->image);
        EXPECT_TRUE(recorded) << recorded.error().message;
        if (profiler != nullptr) {
            profiler->frame_recorded(*m_renderer, **cmd);
        }
        if (readback) {
            presenter.request_readback();
        }
        EXPECT_TRUE(presenter.present());
        if (profiler != nullptr) {
            profiler->end_frame();
        }
        if (!readback) {
            return std::nullopt;
        }
        device().wait_idle();
        auto image = presenter.take_readback();
        EXPECT_TRUE(image.has_value()) << "readback did not complete";
        return image;
    }

    render::StyleLibrary m_styles;
    std::unique_ptr<render::Renderer> m_renderer;
    std::unique_ptr<render::Hud> m_hud;
    scene::MeshData m_mesh;
    render::FrameScene m_frame; ///< the torus draw, the light and the view
    render::GpuLight m_light;
};

} // namespace ink::test
