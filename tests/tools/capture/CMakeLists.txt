# inkwell-capture: unit tests of its pieces, and end-to-end runs of the binary on lavapipe.
ink_add_test(capture_report_tests
    SOURCES capture_report_test.cpp
    LIBS ink::capture ink::test_corpus
    LABELS unit
    TIMEOUT 120)

ink_add_test(capture_tool_tests
    SOURCES capture_tool_test.cpp
    LIBS ink::render ink::styles ink::test_corpus nlohmann_json::nlohmann_json PkgConfig::OIIO
    LABELS tool
    TIMEOUT 900)
add_dependencies(capture_tool_tests inkwell-capture)

# Opens report.html in headless Chromium when /usr/bin/chromium exists (skips otherwise).
ink_add_test(capture_html_tests
    SOURCES capture_html_test.cpp
    LIBS ink::render ink::styles ink::test_corpus PkgConfig::OIIO
    LABELS tool
    TIMEOUT 600)
add_dependencies(capture_html_tests inkwell-capture)
