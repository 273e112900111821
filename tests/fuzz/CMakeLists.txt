# fuzz_gltf: the libFuzzer target over the glTF loader, validation and ECS import. Only in the
# `fuzz` preset (clang; scripts/fuzz), which builds nothing else: the main build stays GCC.
if(NOT INK_FUZZ)
    return()
endif()
add_executable(fuzz_gltf fuzz_gltf.cpp)
target_link_libraries(fuzz_gltf PRIVATE ink::app ink::styles ink::assets ink::scene)
target_link_options(fuzz_gltf PRIVATE -fsanitize=fuzzer)
ink_target_warnings(fuzz_gltf)
