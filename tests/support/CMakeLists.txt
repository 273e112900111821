# Shared test helpers. ink::test_corpus: the glTF corpora and their acceptance rules (no GPU);
# ink::test_support: the GPU fixture (validated device, fails on any validation message).
add_library(ink_test_corpus INTERFACE)
add_library(ink::test_corpus ALIAS ink_test_corpus)
target_include_directories(ink_test_corpus INTERFACE include)
target_link_libraries(ink_test_corpus INTERFACE nlohmann_json::nlohmann_json)

add_library(ink_test_support INTERFACE)
add_library(ink::test_support ALIAS ink_test_support)
target_include_directories(ink_test_support INTERFACE include)
target_link_libraries(ink_test_support INTERFACE ink::gpu Vulkan::Vulkan GTest::gtest)

# ink::test_gltf: small glTF / GLB / PNG files written on the fly (tests/support/src). zlib writes
# the test PNGs (including a real decompression bomb); Debian: zlib1g-dev.
find_package(ZLIB REQUIRED)
add_library(ink_test_gltf STATIC src/gltf_writer.cpp)
add_library(ink::test_gltf ALIAS ink_test_gltf)
target_include_directories(ink_test_gltf PUBLIC include)
target_link_libraries(ink_test_gltf PUBLIC nlohmann_json::nlohmann_json glm::glm PRIVATE ZLIB::ZLIB)
ink_target_warnings(ink_test_gltf)

# log_probe: proves INK_TEST_FAIL_REGEX (cmake/testing.cmake) catches each kind of failure line
# and passes normal output; see tests/support/src/log_probe.cpp.
add_executable(log_probe src/log_probe.cpp)
target_link_libraries(log_probe PRIVATE ink::core)
ink_target_warnings(log_probe)
foreach(kind asan lsan ubsan check assert validation-error validation-warning clean)
    add_test(NAME logs_catch_${kind} COMMAND log_probe ${kind})
    set_tests_properties(logs_catch_${kind} PROPERTIES LABELS unit TIMEOUT 30
                         FAIL_REGULAR_EXPRESSION "${INK_TEST_FAIL_REGEX}")
    if(NOT kind STREQUAL "clean")
        set_tests_properties(logs_catch_${kind} PROPERTIES WILL_FAIL TRUE)
    endif()
endforeach()
