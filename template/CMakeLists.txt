# @NAME@: a hand-drawn game built against the installed Inkwell package.
#   cmake --preset release -DCMAKE_PREFIX_PATH=<where Inkwell is installed>
cmake_minimum_required(VERSION 3.25)
project(@NAME@ VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Inkwell::Inkwell (the framework and its built-in styles), Inkwell::tools_common (the CLI and
# image-file helpers of Inkwell's tools) and ink_target_warnings() (its warning flags).
find_package(Inkwell 0.1 REQUIRED)

# The game's code as a library: the game and its tests link the same code.
add_library(@NAME@_game STATIC src/game.cpp)
target_include_directories(@NAME@_game PUBLIC src)
target_link_libraries(@NAME@_game PUBLIC Inkwell::Inkwell)
ink_target_warnings(@NAME@_game)

add_executable(@NAME@ src/main.cpp)
target_link_libraries(@NAME@ PRIVATE @NAME@_game Inkwell::tools_common)
# The game's own assets are read from its source tree.
target_compile_definitions(@NAME@ PRIVATE GAME_NAME="@NAME@"
                                           GAME_ASSET_DIR="${CMAKE_CURRENT_SOURCE_DIR}/assets")
ink_target_warnings(@NAME@)

enable_testing()
add_executable(@NAME@_tests tests/game_test.cpp)
target_link_libraries(@NAME@_tests PRIVATE @NAME@_game)
ink_target_warnings(@NAME@_tests)
add_test(NAME systems COMMAND @NAME@_tests)
# The whole game for a few frames without a window, on the Vulkan validation layer.
add_test(NAME headless
         COMMAND @NAME@ --headless --frames 10 --validate --width 320 --height 180
                 --out ${CMAKE_BINARY_DIR}/headless.png)
