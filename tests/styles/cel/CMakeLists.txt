# GPU tests of the cel styles on lavapipe with validation on: GPU pixels = CPU reference on a
# colour sweep, and lit-sphere properties (lightness levels, hue, bands).
# INK_TEST_IMAGES=<dir> makes them write their frames there as PNGs.
# The harness is shared with the other style GPU tests (tests/styles/hatch).
add_library(ink_style_render_harness STATIC cel_harness.cpp)
target_include_directories(ink_style_render_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ink_style_render_harness PUBLIC ink::styles ink::test_support
                                                      ink::tools_common GTest::gtest)
ink_target_warnings(ink_style_render_harness)

ink_add_test(cel_render_tests
    SOURCES cel_pattern_test.cpp cel_sphere_test.cpp
    LIBS ink_style_render_harness
    LABELS gpu
    TIMEOUT 600)
add_dependencies(cel_render_tests ink_style_shaders)
