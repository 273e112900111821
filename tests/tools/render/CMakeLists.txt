ink_add_test(render_tool_tests
    SOURCES render_tool_test.cpp
    LIBS PkgConfig::OIIO
    LABELS tool
    TIMEOUT 600)
add_dependencies(render_tool_tests inkwell-render)
