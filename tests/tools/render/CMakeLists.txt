ink_add_test(render_tool_tests
    SOURCES render_tool_test.cpp style_errors_test.cpp
    LIBS ink::test_corpus PkgConfig::OIIO nlohmann_json::nlohmann_json
    LABELS tool
    TIMEOUT 600)
add_dependencies(render_tool_tests inkwell-render)

ink_add_test(render_corpus_tests
    SOURCES render_corpus_test.cpp
    LIBS ink::test_corpus PkgConfig::OIIO
    LABELS tool
    TIMEOUT 1200)
add_dependencies(render_corpus_tests inkwell-render)
