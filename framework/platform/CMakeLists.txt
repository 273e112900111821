# ink_platform: GLFW window and input (no Vulkan here; gpu makes the surface).
add_library(ink_platform src/window.cpp)
add_library(ink::platform ALIAS ink_platform)
target_include_directories(ink_platform PUBLIC include)
target_link_libraries(ink_platform PUBLIC ink::core glm::glm PRIVATE glfw)
ink_target_warnings(ink_platform)
