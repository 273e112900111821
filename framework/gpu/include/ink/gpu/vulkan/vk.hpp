#pragma once
// Backend-internal: Vulkan include and VkResult checking. Only framework/gpu (and gpu tests)
// include headers under ink/gpu/vulkan/.

#include <ink/core/result.hpp>

#include <vulkan/vulkan.h>

#include <string>
#include <string_view>

namespace ink::gpu {

/// The enumerator name of a VkResult ("VK_ERROR_DEVICE_LOST").
const char* vk_result_name(VkResult result);

/// An ErrorKind::Gpu error naming the call and its result; VK_ERROR_DEVICE_LOST is an
/// ErrorKind::DeviceLost error that says so plainly.
Error vk_error(VkResult result, std::string_view what);

/// Aborts with file:line when a Vulkan call that cannot fail in a correct program fails.
[[noreturn]] void vk_fatal(VkResult result, const char* what, const char* file, int line);

} // namespace ink::gpu

/// Returns a Result error from the enclosing function when a Vulkan call fails.
#define INK_VK_TRY(call)                                                                           \
    do {                                                                                           \
        if (VkResult ink_vk_r_ = (call); ink_vk_r_ != VK_SUCCESS) {                                \
            return ::ink::gpu::vk_error(ink_vk_r_, #call);                                         \
        }                                                                                          \
    } while (false)

/// Aborts when a Vulkan call fails (for calls whose failure means a bug or a lost device).
#define INK_VK_CHECK(call)                                                                         \
    do {                                                                                           \
        if (VkResult ink_vk_r_ = (call); ink_vk_r_ != VK_SUCCESS) [[unlikely]] {                   \
            ::ink::gpu::vk_fatal(ink_vk_r_, #call, __FILE__, __LINE__);                            \
        }                                                                                          \
    } while (false)
