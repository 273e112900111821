# ink_gpu: everything that includes <vulkan/vulkan.h>. Public neutral headers (types.hpp,
# device.hpp, command_list.hpp, pipeline_desc.hpp) are what render/ and styles/ use; headers
# under include/ink/gpu/vulkan/ are backend-internal.
add_library(ink_gpu
    src/command_list.cpp
    src/context.cpp
    src/device.cpp
    src/frames.cpp
    src/glfw_surface.cpp
    src/memory.cpp
    src/offscreen_presenter.cpp
    src/pipelines.cpp
    src/range_allocator.cpp
    src/readback.cpp
    src/swapchain_presenter.cpp
    src/types.cpp
    src/upload.cpp
    src/vk.cpp)
add_library(ink::gpu ALIAS ink_gpu)
target_include_directories(ink_gpu PUBLIC include)
target_link_libraries(ink_gpu PUBLIC ink::core PRIVATE Vulkan::Vulkan glfw)
ink_target_warnings(ink_gpu)
# `VkFooInfo info{VK_STRUCTURE_TYPE_FOO}` zero-fills the rest on purpose (the Vulkan idiom).
target_compile_options(ink_gpu PRIVATE -Wno-missing-field-initializers)
