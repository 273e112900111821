#include <ink/app/app.hpp>
#include <ink/core/log.hpp>
#include <ink/core/malloc_tuning.hpp>
#include <ink/platform/window.hpp>
#include <ink/scene/hierarchy.hpp>
#include <ink/scene/transform_system.hpp>

#include <algorithm>

namespace ink::app {

Result<std::unique_ptr<App>> App::create(const AppOptions& options) {
    // Before any Vulkan instance exists (see docs/perf.md).
    tune_malloc();
    log::debug("app", "shaders from {}, assets from {}", shader_dir().string(),
               asset_dir().string());
    std::unique_ptr<App> app(new App());
    app->m_options = options;
    gpu::DeviceOptions device_options;
    device_options.validation = options.validate;
    device_options.device = options.device;
    device_options.pipeline_cache = options.pipeline_cache;
    if (options.windowed) {
        auto window = platform::Window::create(
            {options.title, options.size.width, options.size.height, true, true});
        if (!window) {
            return window.error();
        }
        app->m_window = std::move(*window);
        auto device = gpu::Device::create_windowed(app->m_window->native_handle(), device_options);
        if (!device) {
            return device.error();
        }
        app->m_device = std::move(*device);
        platform::Window* win = app->m_window.get();
        auto presenter = gpu::SwapchainPresenter::create(
            *app->m_device,
            [win] {
                return gpu::Extent{win->framebuffer_width(), win->framebuffer_height()};
            },
            options.vsync);
        if (!presenter) {
            return presenter.error();
        }
        app->m_presenter = std::move(*presenter);
    } else {
        auto device = gpu::Device::create(device_options);
        if (!device) {
            return device.error();
        }
        app->m_device = std::move(*device);
        auto offscreen = std::make_unique<gpu::OffscreenPresenter>(*app->m_device, options.size);
        app->m_offscreen = offscreen.get();
        app->m_presenter = std::move(offscreen);
    }
    app->m_renderer = std::make_unique<render::Renderer>(*app->m_device, app->m_styles);
    app->m_style_system = std::make_unique<render::StyleSystem>(*app->m_renderer);

    app->m_world = std::make_unique<ecs::World>();
    ecs::World& world = *app->m_world;
    scene::install_hierarchy_hooks(world);
    world.set_resource<Time>();
    world.set_resource<platform::InputState>();
    world.set_resource<render::FrameScene>();
    scene::add_transform_system(app->m_schedule);
    render::StyleSystem* style_system = app->m_style_system.get();
    app->m_schedule.add_system(ecs::Stage::RenderPrepare, "style_system",
                               [style_system](ecs::World& w) { style_system->prepare(w); });

    const timing::Clock& clock = options.clock != nullptr ? *options.clock : app->m_steady;
    app->m_profiler = std::make_unique<render::FrameProfiler>(clock, app->m_device->info(),
                                                              app->m_renderer->pass_names());
    if (options.hud) {
        auto hud = render::Hud::create(*app->m_device);
        if (!hud) {
            return hud.error();
        }
        app->m_hud = std::move(*hud);
        app->m_renderer->set_overlay(app->m_hud->overlay());
    }
    app->m_fixed = std::make_unique<timing::FixedStep>(options.fixed_hz, options.max_fixed_steps);
    return app;
}

App::~App() {
    if (m_device) {
        m_device->wait_idle();
    }
    // The renderer's GPU resources go before the device; the world holds only handles.
    m_world.reset();
    m_hud.reset();
    m_presenter.reset();
    m_renderer.reset();
    m_device.reset();
}

Result<void> App::prepare() {
    if (m_styles.size() == 0) {
        return error(ErrorKind::InvalidInput,
                     "no style is registered: add style plugins (e.g. styles::BuiltinStyles) "
                     "before App::prepare()");
    }
    m_schedule.run_startup(*m_world);
    INK_TRY(m_renderer->finish_uploads());
    scene::propagate_transforms(*m_world);
    m_styles.unfreeze();
    INK_TRY(m_styles.prewarm(*m_device, m_style_system->prewarm_keys(*m_world)));
    INK_TRY(m_renderer->prepare(m_presenter->format()));
    if (m_hud) {
        INK_TRY(m_hud->prepare(m_presenter->format()));
    }
    m_styles.freeze();
    // Plugins may have added passes since the profiler was made: time every pass by name.
    if (m_profiler->pass_names() != m_renderer->pass_names() &&
        !m_profiler->current_serial().has_value()) {
        const timing::Clock& clock = m_options.clock != nullptr ? *m_options.clock : m_steady;
        m_profiler = std::make_unique<render::FrameProfiler>(clock, m_device->info(),
                                                             m_renderer->pass_names());
    }
    m_prepared = true;
    return {};
}

Result<std::uint64_t> App::prewarm() {
    const std::uint64_t before = m_device->pipelines_created();
    if (!m_prepared) {
        INK_TRY(prepare());
    } else {
        INK_TRY(m_styles.prewarm(*m_device, m_style_system->prewarm_keys(*m_world)));
    }
    return m_device->pipelines_created() - before;
}

Result<bool> App::frame() {
    if (!m_prepared) {
        INK_TRY(prepare());
    }
    // The frame starts by waiting for its slot's previous use (frame N-2); that wait is part
    // of the frame time, and it hands the profiler frame N-2's GPU times.
    auto cmd = m_device->begin_frame();
    if (!cmd) {
        return cmd.error();
    }
    m_profiler->begin_frame(*m_device);
    const std::int64_t last_ns = m_profiler->cpu().frames() > 0 ? m_profiler->cpu().last_ns() : 0;

    bool quit = false;
    if (m_window) {
        m_window->poll();
        m_world->resource<platform::InputState>() = m_window->input();
        quit = m_window->should_close();
    }
    Time& time = m_world->resource<Time>();
    time.delta_seconds = static_cast<double>(last_ns) * 1e-9;
    time.elapsed_seconds += time.delta_seconds;
    time.fixed_steps = m_fixed->advance(last_ns);
    time.fixed_step_seconds = m_fixed->step_seconds();
    time.alpha = m_fixed->alpha();

    const gpu::Extent extent = m_presenter->extent();
    if (extent.width > 0 && extent.height > 0) {
        m_world->resource<render::FrameScene>().aspect =
            static_cast<float>(extent.width) / static_cast<float>(extent.height);
    }
    if (m_hud) {
        if (m_window && m_options.hud_key && m_window->input().was_pressed(*m_options.hud_key)) {
            m_hud->toggle();
        }
        m_hud->update(*m_profiler);
    }
    m_schedule.run_frame(*m_world, time.fixed_steps);
    auto rendered = render_frame(**cmd);
    m_profiler->end_frame();
    if (!rendered) {
        return rendered.error();
    }
    ++time.frame;
    return !quit && !m_world->resource<platform::InputState>().quit_requested;
}

Result<void> App::render_frame(gpu::CommandList& cmd) {
    auto target = m_presenter->acquire();
    if (!target) {
        m_device->abandon_frame();
        return target.error();
    }
    if (!*target || (m_window && m_window->minimized())) {
        if (*target) {
            // Acquired as the window minimised: present an empty frame to hand it back.
            render::FrameScene empty;
            INK_TRY(m_renderer->plan_frame(empty));
            INK_TRY(m_renderer->record(cmd, empty, (*target)->image));
            m_profiler->frame_recorded(*m_renderer, cmd);
            return m_presenter->present();
        }
        m_device->abandon_frame();
        if (m_window) {
            m_window->wait_events(0.05); // do not spin while minimised
        }
        return {};
    }
    render::FrameScene& scene = m_world->resource<render::FrameScene>();
    scene.time = static_cast<float>(m_world->resource<Time>().elapsed_seconds);
    if (auto r = m_renderer->record(cmd, scene, (*target)->image); !r) {
        m_device->abandon_frame();
        return r;
    }
    m_last_stats = cmd.stats();
    m_profiler->frame_recorded(*m_renderer, cmd);
    return m_presenter->present();
}

Result<void> App::run(std::uint64_t max_frames) {
    for (std::uint64_t i = 0; max_frames == 0 || i < max_frames; ++i) {
        auto more = frame();
        if (!more) {
            return more.error();
        }
        if (!*more) {
            break;
        }
    }
    m_device->wait_idle();
    return {};
}

} // namespace ink::app
