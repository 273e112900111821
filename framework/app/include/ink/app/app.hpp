#pragma once
// The App: owns the world, the schedule, the GPU device, the renderer and the presenter, and runs
// the frame: input -> fixed_update (0..n) -> update -> post_update (transforms) ->
// render_prepare (style system) -> render -> present or read back -> timing.

#include <ink/core/paths.hpp> // registers the installed package's data folder (see there)
#include <ink/core/result.hpp>
#include <ink/ecs/schedule.hpp>
#include <ink/ecs/world.hpp>
#include <ink/gpu/device.hpp>
#include <ink/gpu/presenter.hpp>
#include <ink/platform/input.hpp>
#include <ink/render/frame_profiler.hpp>
#include <ink/render/hud.hpp>
#include <ink/render/renderer.hpp>
#include <ink/render/style_library.hpp>
#include <ink/render/style_system.hpp>
#include <ink/timing/clock.hpp>
#include <ink/timing/fixed_step.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace ink::platform {
class Window;
}

namespace ink::app {

/// How to create an App.
struct AppOptions {
    std::string title = "Inkwell";
    bool windowed = false; ///< false: headless (offscreen target, read back on request)
    gpu::Extent size{1280, 720};
    bool validate = false; ///< Vulkan validation layer (any message fails tests)
    std::string device;    ///< "", "cpu", "gpu" or a device-name substring
    bool vsync = true;
    double fixed_hz = 64.0; ///< fixed_update rate (64 Hz: see docs/timing.md)
    int max_fixed_steps = 8;
    const timing::Clock* clock = nullptr; ///< injectable clock (tests, captures); default steady
    std::string pipeline_cache;           ///< "" default location, "none" off
    bool hud = false;                     ///< statistics overlay (F1 toggles it in a window)
    /// The window key that toggles the HUD; nullopt: none (the application binds its own).
    std::optional<platform::Key> hud_key = platform::Key::F1;
};

/// World resource: frame time as the systems see it.
struct Time {
    double delta_seconds = 0.0;   ///< last frame's duration
    double elapsed_seconds = 0.0; ///< since the first frame
    double fixed_step_seconds = 1.0 / 64.0;
    double alpha = 0.0;  ///< fixed-step interpolation factor in [0, 1)
    int fixed_steps = 0; ///< fixed_update runs this frame
    std::uint64_t frame = 0;
};

/// Owns everything a running game needs. Not movable.
class App {
  public:
    static Result<std::unique_ptr<App>> create(const AppOptions& options);
    App(const App&) = delete;
    App& operator=(const App&) = delete;
    ~App();

    [[nodiscard]] ecs::World& world() { return *m_world; }
    [[nodiscard]] ecs::Schedule& schedule() { return m_schedule; }
    [[nodiscard]] gpu::Device& device() { return *m_device; }
    [[nodiscard]] render::Renderer& renderer() { return *m_renderer; }
    [[nodiscard]] render::StyleLibrary& styles() { return m_styles; }
    [[nodiscard]] gpu::Presenter& presenter() { return *m_presenter; }
    /// The offscreen presenter when headless (nullptr when windowed).
    [[nodiscard]] gpu::OffscreenPresenter* offscreen() { return m_offscreen; }
    /// The window when windowed (nullptr when headless).
    [[nodiscard]] platform::Window* window() { return m_window.get(); }
    /// The statistics overlay (nullptr unless AppOptions::hud).
    [[nodiscard]] render::Hud* hud() { return m_hud.get(); }
    /// CPU frame times, GPU pass times (two frames late) and command counters of every frame.
    [[nodiscard]] const render::FrameProfiler& profiler() const { return *m_profiler; }
    [[nodiscard]] const AppOptions& options() const { return m_options; }

    /// Runs `plugin.build(*this)`: plugins register styles (styles().add), passes
    /// (renderer().add_pass), components and systems. The framework registers no style; an
    /// application adds the ones it uses before loading a scene.
    template <class P>
    App& add_plugin(P&& plugin) {
        plugin.build(*this);
        return *this;
    }
    /// Registers a style program (what style plugins call); the first is the default style.
    Result<scene::StyleId> add_style(std::unique_ptr<render::StyleProgram> program) {
        return m_styles.add(std::move(program));
    }
    /// The render_prepare system that turns the world into the frame's draw list.
    [[nodiscard]] render::StyleSystem& style_system() { return *m_style_system; }

    /// Runs startup systems, computes transforms, and creates the pipeline of every key the
    /// world uses (and every registered style for every object, so style changes at run time do
    /// not compile in the frame). Call after loading, before the first frame; again after
    /// loading more.
    Result<void> prepare();
    /// Creates the pipelines of keys the world uses now that the last prewarm did not (after a
    /// run-time change of a parameter that is a specialisation constant, such as cel shades);
    /// compiles, so call it between frames, not every frame. Returns how many it created.
    Result<std::uint64_t> prewarm();
    /// One frame. Returns false when the app should stop (window closed, quit requested).
    Result<bool> frame();
    /// Frames until frame() returns false, or `max_frames` frames when non-zero.
    Result<void> run(std::uint64_t max_frames = 0);

    /// Command stats of the last recorded frame.
    [[nodiscard]] const gpu::CommandStats& last_stats() const { return m_last_stats; }

  private:
    App() = default;
    Result<void> render_frame(gpu::CommandList& cmd);

    AppOptions m_options;
    std::unique_ptr<platform::Window> m_window;
    std::unique_ptr<gpu::Device> m_device;
    render::StyleLibrary m_styles;
    std::unique_ptr<render::Renderer> m_renderer;
    std::unique_ptr<render::StyleSystem> m_style_system;
    std::unique_ptr<gpu::Presenter> m_presenter;
    gpu::OffscreenPresenter* m_offscreen = nullptr;
    std::unique_ptr<ecs::World> m_world;
    ecs::Schedule m_schedule;
    timing::SteadyClock m_steady;
    std::unique_ptr<render::FrameProfiler> m_profiler;
    std::unique_ptr<render::Hud> m_hud;
    std::unique_ptr<timing::FixedStep> m_fixed;
    gpu::CommandStats m_last_stats;
    bool m_prepared = false;
};

} // namespace ink::app
