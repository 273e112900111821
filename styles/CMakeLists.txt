# ink_styles: one folder per style, GLSL next to the C++ that describes its pipelines.
# styles/common holds the shared GLSL (frame, colour, lighting, HSL, quantizers) and its C++
# reference.

# ink_style_data: the GPU-free part of the styles (the colour-math reference the tests compare
# GPU pixels with), so CPU tests need no Vulkan.
add_library(ink_style_data
    common/color_math.cpp
    common/tam_math.cpp)
add_library(ink::style_data ALIAS ink_style_data)
target_include_directories(ink_style_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                 ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ink_style_data
    PUBLIC ink::core ink::scene glm::glm)
ink_target_warnings(ink_style_data)

add_library(ink_styles
    builtin.cpp
    cel/cel_style.cpp
    hatch/hatch_style.cpp
    hatch/tam_set.cpp
    plain/plain_style.cpp)
add_library(ink::styles ALIAS ink_styles)
target_include_directories(ink_styles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                              ${CMAKE_CURRENT_SOURCE_DIR})
add_subdirectory(outline)
target_link_libraries(ink_styles PUBLIC ink::render ink::style_data ink::tam ink::outline)
ink_target_warnings(ink_styles)
ink_add_shaders(ink_style_shaders SOURCES
    plain/mesh.vert
    plain/plain.frag
    cel/cel.frag
    hatch/hatch.frag
    # plain reads none of the optional varyings by itself; cel its style data, from v_draw
    # unless the pipeline passes it in the base colour's alpha (render::SPEC_STYLE_IN_ALPHA).
    VARIED plain/mesh.vert@0 plain/plain.frag@0 cel/cel.frag@0
    INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(ink_styles ink_style_shaders)
