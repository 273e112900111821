# ink_tools_common: what the command-line tools share (CLI contract, image files, text
# labels drawn with Dear ImGui's built-in font on the CPU).
# CLI11 (Debian libcli11-dev) gives every tool a truthful --help and uniform errors.
ink_find_package(CLI11)
add_library(ink_tools_common src/cli.cpp src/image_file.cpp src/text.cpp)
add_library(ink::tools_common ALIAS ink_tools_common)
target_include_directories(ink_tools_common PUBLIC include)
target_link_libraries(ink_tools_common PUBLIC ink::core ink::gpu CLI11::CLI11 PRIVATE PkgConfig::OIIO
                                        PkgConfig::IMGUI)
ink_target_warnings(ink_tools_common)
