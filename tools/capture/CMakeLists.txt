# inkwell-capture: headless per-style performance capture (docs/capture.md). The measurement
# and report code is a library so tests can check the statistics and writers directly.
add_library(ink_capture STATIC
    camera_path.cpp
    capture_run.cpp
    contact_sheet.cpp
    progress.cpp
    report_files.cpp
    report_folder.cpp
    report_html.cpp
    report_json.cpp
    statistics.cpp
    svg_charts.cpp)
add_library(ink::capture ALIAS ink_capture)
target_include_directories(ink_capture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ink_capture PUBLIC ink::app ink::timing ink::tools_common
                                         nlohmann_json::nlohmann_json)
ink_target_warnings(ink_capture)
# Part of the tool, not of the package.
set_target_properties(ink_capture PROPERTIES INK_INSTALL OFF)

add_executable(inkwell-capture main.cpp)
target_link_libraries(inkwell-capture PRIVATE ink::capture ink::styles)
ink_target_warnings(inkwell-capture)
