#include <ink/gpu/vulkan/vk.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace ink::gpu {

const char* vk_result_name(VkResult result) {
    switch (result) {
#define INK_CASE(x)                                                                                \
    case x:                                                                                        \
        return #x
        INK_CASE(VK_SUCCESS);
        INK_CASE(VK_NOT_READY);
        INK_CASE(VK_TIMEOUT);
        INK_CASE(VK_EVENT_SET);
        INK_CASE(VK_EVENT_RESET);
        INK_CASE(VK_INCOMPLETE);
        INK_CASE(VK_ERROR_OUT_OF_HOST_MEMORY);
        INK_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY);
        INK_CASE(VK_ERROR_INITIALIZATION_FAILED);
        INK_CASE(VK_ERROR_DEVICE_LOST);
        INK_CASE(VK_ERROR_MEMORY_MAP_FAILED);
        INK_CASE(VK_ERROR_LAYER_NOT_PRESENT);
        INK_CASE(VK_ERROR_EXTENSION_NOT_PRESENT);
        INK_CASE(VK_ERROR_FEATURE_NOT_PRESENT);
        INK_CASE(VK_ERROR_INCOMPATIBLE_DRIVER);
        INK_CASE(VK_ERROR_TOO_MANY_OBJECTS);
        INK_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED);
        INK_CASE(VK_ERROR_FRAGMENTED_POOL);
        INK_CASE(VK_ERROR_OUT_OF_POOL_MEMORY);
        INK_CASE(VK_ERROR_SURFACE_LOST_KHR);
        INK_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR);
        INK_CASE(VK_SUBOPTIMAL_KHR);
        INK_CASE(VK_ERROR_OUT_OF_DATE_KHR);
        INK_CASE(VK_PIPELINE_COMPILE_REQUIRED);
#undef INK_CASE
    default:
        return "VK_RESULT_UNKNOWN";
    }
}

Error vk_error(VkResult result, std::string_view what) {
    if (result == VK_ERROR_DEVICE_LOST) {
        return Error{ErrorKind::DeviceLost, "the GPU device was lost (driver crash, reset or "
                                            "hang): " +
                                                std::string(what) + " returned " +
                                                vk_result_name(result)};
    }
    return Error{ErrorKind::Gpu, std::string(what) + " failed: " + vk_result_name(result)};
}

void vk_fatal(VkResult result, const char* what, const char* file, int line) {
    std::fprintf(stderr, "%s:%d: %s failed: %s%s\n", file, line, what, vk_result_name(result),
                 result == VK_ERROR_DEVICE_LOST ? " (the GPU device was lost)" : "");
    std::fflush(stderr);
    std::abort();
}

} // namespace ink::gpu
