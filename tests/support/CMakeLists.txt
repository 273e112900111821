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
