#include <ink/app/app.hpp>
#include <ink/core/log.hpp>
#include <ink/core/malloc_tuning.hpp>
#include <ink/platform/window.hpp>
#include <ink/render/style_params.hpp>
#include <ink/scene/hierarchy.hpp>
#include <ink/scene/transform_system.hpp>
#include <ink/styles/builtin.hpp>

#include <algorithm>

namespace ink::app {

Result<std::unique_ptr<App>> App::create(const AppOptions& options) {
    // Before any Vulkan instance exists (see docs/perf.md).
    tune_malloc();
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
    styles::register_builtin_styles(app->m_styles);
    app->m_renderer = std::make_unique<render::Renderer>(*app->m_device, app->m_styles);

    app->m_world = std::make_unique<ecs::World>();
    ecs::World& world = *app->m_world;
    scene::install_hierarchy_hooks(world);
    world.set_resource<Time>();
    world.set_resource<platform::InputState>();
    world.set_resource<render::FrameScene>();
    world.set_resource<render::RendererRef>(render::RendererRef{app->m_renderer.get()});
    scene::add_transform_system(app->m_schedule);
    app->m_schedule.add_system(ecs::Stage::RenderPrepare, "style_system", &render::prepare_frame);

    const timing::Clock& clock = options.clock != nullptr ? *options.clock : app->m_steady;
    app->m_profiler = std::make_unique<render::FrameProfiler>(clock, app->m_device->info());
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
    m_schedule.run_startup(*m_world);
    INK_TRY(m_renderer->finish_uploads());
    scene::propagate_transforms(*m_world);
    std::vector<render::PipelineKey> keys = render::collect_keys(*m_world);
    // Also every registered style under the same flags: switching an object's style at run
    // time then never compiles a pipeline inside the frame.
    const std::size_t used = keys.size();
    for (std::size_t i = 0; i < used; ++i) {
        for (int model = 0; model < scene::SHADING_MODEL_COUNT; ++model) {
            if (m_styles.find(static_cast<scene::ShadingModel>(model)) == nullptr) {
                continue;
            }
            // The fields that model selects, with this key's shades or bands where it has them.
            scene::Style style;
            style.model = static_cast<scene::ShadingModel>(model);
            style.shades = keys[i].shades != 0 ? keys[i].shades : style.shades;
            style.bands = keys[i].bands != 0 ? keys[i].bands : style.bands;
            const render::PipelineKey selected = render::style_pipeline_key(style);
            render::PipelineKey k = keys[i];
            k.model = selected.model;
            k.shades = selected.shades;
            k.bands = selected.bands;
            if (std::find(keys.begin(), keys.end(), k) == keys.end()) {
                keys.push_back(k);
            }
        }
    }
    keys.push_back(render::PipelineKey{}); // the fallback plain pipeline
    INK_TRY(m_styles.prewarm(*m_device, keys));
    INK_TRY(m_renderer->prepare(m_presenter->format()));
    if (m_hud) {
        INK_TRY(m_hud->prepare(m_presenter->format()));
    }
    m_styles.freeze();
    m_prepared = true;
    return {};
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
        if (m_window && m_window->input().was_pressed(platform::Key::F1)) {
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
            render::FrameInput input;
            input.draws = &empty.draws;
            INK_TRY(m_renderer->record(cmd, input, (*target)->image));
            m_profiler->frame_recorded(*m_renderer, cmd);
            return m_presenter->present();
        }
        m_device->abandon_frame();
        if (m_window) {
            m_window->wait_events(0.05); // do not spin while minimised
        }
        return {};
    }
    const render::FrameScene& scene = m_world->resource<render::FrameScene>();
    render::FrameInput input;
    input.view = scene.view;
    input.lights = scene.lights;
    input.draws = &scene.draws;
    input.time = static_cast<float>(m_world->resource<Time>().elapsed_seconds);
    if (auto r = m_renderer->record(cmd, input, (*target)->image); !r) {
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
