#pragma once
// The set-up the window tests share: a GLFW window, a windowed device with validation on, a
// swapchain presenter (vsync) and a renderer with one torus in the plain style, its pipeline
// prewarmed and the style library frozen.

#include <ink/core/result.hpp>
#include <ink/gpu/device.hpp>
#include <ink/gpu/presenter.hpp>
#include <ink/platform/window.hpp>
#include <ink/render/procedural.hpp>
#include <ink/render/renderer.hpp>
#include <ink/render/style_library.hpp>
#include <ink/styles/builtin.hpp>

#include <memory>

namespace ink::test {

struct WindowScene {
    // Declared in creation order, so members are destroyed renderer first, window last.
    std::unique_ptr<platform::Window> window;
    std::unique_ptr<gpu::Device> device;
    std::unique_ptr<gpu::SwapchainPresenter> presenter;
    render::StyleLibrary styles;
    std::unique_ptr<render::Renderer> renderer;
    scene::MeshData mesh;
    render::DrawList draws;
    render::DrawItem item;

    /// Opens everything; the error says which step failed.
    static Result<std::unique_ptr<WindowScene>> create(const platform::WindowOptions& options,
                                                       const render::ObjectData& object) {
        auto s = std::make_unique<WindowScene>();
        auto window = platform::Window::create(options);
        if (!window) {
            return window.error();
        }
        s->window = std::move(*window);
        gpu::DeviceOptions device_options;
        device_options.validation = true;
        device_options.pipeline_cache = "none";
        auto device = gpu::Device::create_windowed(s->window->native_handle(), device_options);
        if (!device) {
            return device.error();
        }
        s->device = std::move(*device);
        platform::Window& win = *s->window;
        auto presenter = gpu::SwapchainPresenter::create(
            *s->device,
            [&win] {
                return gpu::Extent{win.framebuffer_width(), win.framebuffer_height()};
            },
            true);
        if (!presenter) {
            return presenter.error();
        }
        s->presenter = std::move(*presenter);

        INK_TRY(styles::add_builtin_styles(s->styles));
        s->renderer = std::make_unique<render::Renderer>(*s->device, s->styles);
        s->mesh = render::make_torus();
        auto mesh = s->renderer->add_mesh(s->mesh);
        if (!mesh) {
            return mesh.error();
        }
        INK_TRY(s->renderer->finish_uploads());
        s->item.mesh = *mesh;
        s->item.material = s->renderer->default_material();
        s->item.object = s->draws.add_object(object);
        s->draws.items.push_back(s->item);
        const render::PipelineKey keys[] = {s->item.key};
        INK_TRY(s->styles.prewarm(*s->device, keys));
        s->styles.freeze();
        return s;
    }
};

} // namespace ink::test
