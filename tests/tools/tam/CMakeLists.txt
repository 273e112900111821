if(INK_BUILD_TESTS)
    ink_add_test(tam_tests
        SOURCES stroke_test.cpp tam_properties_test.cpp tam_io_test.cpp
        LIBS ink::tam nlohmann_json::nlohmann_json
        LABELS unit
        TIMEOUT 600)
    # White-box tests of the canvas read the library's internal header.
    target_include_directories(tam_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/tam/src)

    # The committed default TAMs (assets/tams/): loaded, checked and regenerated.
    ink_add_test(tam_assets_tests SOURCES tam_assets_test.cpp LIBS ink::tam LABELS loader
        TIMEOUT 900)

    ink_add_test(tam_cli_tests SOURCES cli_test.cpp LIBS ink::tam ink::test_corpus LABELS tool
        TIMEOUT 300)
    add_dependencies(tam_cli_tests inkwell-tam)
endif()

# Helper that renders docs/images/tam-<style>.png from a TAM folder (not run by ctest).
add_executable(tam-doc-grid doc_grid.cpp)
target_link_libraries(tam-doc-grid PRIVATE ink::tam)
ink_target_warnings(tam-doc-grid)
