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
include(warnings)
include(sanitizers)
include(shaders)
include(subdirs)

find_package(Threads REQUIRED)
find_package(Vulkan REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(PkgConfig REQUIRED)
# OpenImageIO through pkg-config: Debian's CMake config references tool binaries and Python
# bindings from other packages and fails when they are not installed.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# Where the runtime looks for compiled SPIR-V and the repo's assets.
set(INK_SHADER_DIR ${CMAKE_BINARY_DIR}/shaders)
set(INK_ASSET_DIR ${CMAKE_CURRENT_SOURCE_DIR}/assets)

add_subdirectory(framework)
add_subdirectory(styles)
add_subdirectory(tools)
add_subdirectory(game)

if(INK_BUILD_TESTS OR INK_BUILD_BENCHMARKS)
    enable_testing()
    add_subdirectory(tests)
elseif(INK_FUZZ)
    add_subdirectory(tests/fuzz)
endif()
