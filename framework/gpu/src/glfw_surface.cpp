// Windowed device creation: the GLFW surface and the instance extensions it needs.
#include <ink/gpu/device.hpp>
#include <ink/gpu/vulkan/context.hpp>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

namespace ink::gpu {

Result<std::unique_ptr<Device>> Device::create_windowed(void* glfw_window,
                                                        const DeviceOptions& options) {
    ContextOptions ctx;
    ctx.validation = options.validation;
    ctx.device = options.device;
    std::uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    if (names == nullptr) {
        return error(ErrorKind::Unsupported, "GLFW reports no Vulkan surface extensions");
    }
    for (std::uint32_t i = 0; i < count; ++i) {
        ctx.instance_extensions.emplace_back(names[i]);
    }
    auto* window = static_cast<GLFWwindow*>(glfw_window);
    ctx.surface_factory = [window](VkInstance instance) -> Result<VkSurfaceKHR> {
        VkSurfaceKHR surface = VK_NULL_HANDLE;
        INK_VK_TRY(glfwCreateWindowSurface(instance, window, nullptr, &surface));
        return surface;
    };
    auto context = Context::create(ctx);
    if (!context) {
        return context.error();
    }
    return create(std::move(*context), options);
}

} // namespace ink::gpu
