# ink_styles: one folder per style, GLSL next to the C++ that describes its pipelines.
# styles/common holds the shared GLSL (frame, colour, lighting) and its C++ reference.
add_library(ink_styles
    builtin.cpp
    plain/plain_style.cpp)
add_library(ink::styles ALIAS ink_styles)
target_include_directories(ink_styles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                              ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ink_styles PUBLIC ink::render)
ink_target_warnings(ink_styles)
ink_add_shaders(ink_style_shaders SOURCES
    plain/mesh.vert
    plain/plain.frag)
add_dependencies(ink_styles ink_style_shaders)
