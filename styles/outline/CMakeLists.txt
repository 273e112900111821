# ink_outline: the outline passes (inverted hull, image-space edges) as a plugin, and what the
# tools' --outline flags need. See docs/outlines.md.
add_library(ink_outline
    edge_pass.cpp
    hull_pass.cpp
    outline.cpp)
add_library(ink::outline ALIAS ink_outline)
target_include_directories(ink_outline PUBLIC ${PROJECT_SOURCE_DIR}/styles/include
                                       PRIVATE ${PROJECT_SOURCE_DIR}/styles)
target_link_libraries(ink_outline PUBLIC ink::render)
ink_target_warnings(ink_outline)
ink_add_shaders(ink_outline_shaders SOURCES
    hull.vert
    hull.frag
    edges.vert
    edges.frag)
add_dependencies(ink_outline ink_outline_shaders)
