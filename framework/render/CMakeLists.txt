# ink_render: API-neutral frame (draw lists, passes, targets, the style library). Includes only
# the neutral ink/gpu headers, never Vulkan.
add_library(ink_render
    src/builtin_passes.cpp
    src/camera.cpp
    src/draw_list.cpp
    src/frame_profiler.cpp
    src/hud.cpp
    src/object_look.cpp
    src/procedural.cpp
    src/renderer.cpp
    src/style_library.cpp
    src/style_system.cpp)
add_library(ink::render ALIAS ink_render)
target_include_directories(ink_render PUBLIC include)
target_link_libraries(ink_render PUBLIC ink::core ink::ecs ink::gpu ink::scene ink::timing glm::glm
                                 PRIVATE PkgConfig::IMGUI)
ink_target_warnings(ink_render)
ink_add_shaders(ink_render_shaders SOURCES shaders/fullscreen.vert shaders/composite.frag
                                           shaders/hud.vert shaders/hud.frag)
add_dependencies(ink_render ink_render_shaders)
