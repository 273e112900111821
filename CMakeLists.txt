cmake_minimum_required(VERSION 3.25)
project(Inkwell VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(INK_BUILD_TESTS "Build the test suite" ON)
option(INK_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
option(INK_FUZZ "Build the libFuzzer targets (clang; the fuzz preset, scripts/fuzz)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(install)
include(warnings)
include(sanitizers)
include(shaders)
include(subdirs)

# Dependencies of what the package exports go through ink_find_package / ink_pkg_check_modules,
# so InkwellConfig.cmake finds them again for the package's users (cmake/install.cmake).
find_package(PkgConfig REQUIRED)
ink_find_package(Threads)
ink_find_package(Vulkan)
ink_find_package(glfw3 3.3)
ink_find_package(glm)
ink_find_package(spdlog)
ink_find_package(nlohmann_json 3.10)
ink_find_package(TinyGLTF)
# OpenImageIO through pkg-config: Debian's CMake config references tool binaries and Python
# bindings from other packages and fails when they are not installed.
ink_pkg_check_modules(OIIO OpenImageIO)
ink_pkg_check_modules(IMGUI imgui)
# Bullet for the sample game's collision, which the capture's walk links too.
ink_pkg_check_modules(BULLET bullet)

# The build tree is laid out like an install: executables in build/bin, compiled SPIR-V in
# build/share/inkwell/shaders and the repo's assets linked at build/share/inkwell/assets, so
# the runtime finds both from the executable alone (framework/core/src/paths.cpp).
set(INK_SHADER_DIR ${INK_BUILD_DATA_DIR}/shaders)
set(INK_ASSET_DIR ${CMAKE_CURRENT_SOURCE_DIR}/assets)
file(MAKE_DIRECTORY ${INK_BUILD_DATA_DIR})
file(CREATE_LINK ${INK_ASSET_DIR} ${INK_BUILD_DATA_DIR}/assets SYMBOLIC)

add_subdirectory(framework)
add_subdirectory(styles)
add_subdirectory(tools)
add_subdirectory(game)

# Inkwell::Inkwell, what a game links: the framework and the built-in styles.
add_library(ink_inkwell INTERFACE)
add_library(ink::inkwell ALIAS ink_inkwell)
target_link_libraries(ink_inkwell INTERFACE ink::core ink::ecs ink::scene ink::timing
                                            ink::platform ink::gpu ink::render ink::assets
                                            ink::app ink::styles)
set_target_properties(ink_inkwell PROPERTIES EXPORT_NAME Inkwell)

if(INK_BUILD_TESTS OR INK_BUILD_BENCHMARKS)
    enable_testing()
    add_subdirectory(tests)
elseif(INK_FUZZ)
    add_subdirectory(tests/fuzz)
endif()

ink_install_package()
