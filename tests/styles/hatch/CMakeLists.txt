# Tests of hatch and combined: the tone-selection reference, the TAM set and the parser without a
# GPU (unit), and GPU tests on lavapipe with validation on (tone per lightness bin, combined =
# hatch x cel, no tone popping, triplanar without seams, per-object TAMs, the tools).
# INK_TEST_IMAGES=<dir> makes the GPU tests write their frames there as PNGs.
ink_add_test(hatch_style_tests
    SOURCES hatch_style_test.cpp
    LIBS ink::styles nlohmann_json::nlohmann_json
    LABELS unit)

ink_add_test(hatch_render_tests
    SOURCES hatch_render_test.cpp
    LIBS ink_style_render_harness ink::assets
    LABELS gpu
    TIMEOUT 900)
add_dependencies(hatch_render_tests ink_style_shaders)

ink_add_test(hatch_tool_tests
    SOURCES hatch_tool_test.cpp
    LIBS ink::render_tool ink::capture ink::styles ink::test_support PkgConfig::OIIO
         nlohmann_json::nlohmann_json
    LABELS gpu
    TIMEOUT 900)
add_dependencies(hatch_tool_tests ink_style_shaders inkwell-capture)
