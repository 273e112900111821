# inkwell-render: one frame to an image. The tool is a library so tests run exactly what the
# binary runs, with extra plugins.
add_library(ink_render_tool STATIC render_tool.cpp)
add_library(ink::render_tool ALIAS ink_render_tool)
target_include_directories(ink_render_tool PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ink_render_tool PUBLIC ink::app ink::tools_common
                                      PRIVATE nlohmann_json::nlohmann_json)
ink_target_warnings(ink_render_tool)
# Part of the tool, not of the package.
set_target_properties(ink_render_tool PROPERTIES INK_INSTALL OFF)

add_executable(inkwell-render main.cpp)
target_link_libraries(inkwell-render PRIVATE ink::render_tool ink::styles)
ink_target_warnings(inkwell-render)
