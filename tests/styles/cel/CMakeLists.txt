# GPU tests of the cel styles on lavapipe with validation on: GPU pixels = CPU reference on a
# colour sweep, and lit-sphere properties (lightness levels, hue, bands).
# INK_TEST_IMAGES=<dir> makes them write their frames there as PNGs.
ink_add_test(cel_render_tests
    SOURCES cel_harness.cpp cel_pattern_test.cpp cel_sphere_test.cpp
    LIBS ink::styles ink::test_support ink::tools_common
    LABELS gpu
    TIMEOUT 600)
add_dependencies(cel_render_tests ink_style_shaders)
