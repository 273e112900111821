# A style that exists only in the tests (test-stripes), registered through the public plugin API,
# rendered by the render tool's own code and measured by the capture: the proof that adding a
# style touches nothing under framework/ or styles/.
ink_add_shaders(test_style_shaders SOURCES test_stripes.frag)
ink_add_test(test_style_tests
    SOURCES stripes_style.cpp stripes_style_test.cpp
    LIBS ink::render_tool ink::capture ink::styles ink::test_support PkgConfig::OIIO
         nlohmann_json::nlohmann_json
    LABELS gpu
    TIMEOUT 600)
add_dependencies(test_style_tests test_style_shaders)
