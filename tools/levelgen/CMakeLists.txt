# inkwell-levelgen: the generator of the sample game's level (assets/levels/courtyard.gltf).
# The shapes and the glTF builder are a library: the game's tests write small levels with it.
add_library(ink_levelgen STATIC shapes.cpp gltf_builder.cpp courtyard.cpp)
add_library(ink::levelgen ALIAS ink_levelgen)
target_include_directories(ink_levelgen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ink_levelgen PUBLIC ink::core ink::scene ink::render glm::glm
                                          nlohmann_json::nlohmann_json)
ink_target_warnings(ink_levelgen)

add_executable(inkwell-levelgen main.cpp)
target_link_libraries(inkwell-levelgen PRIVATE ink::levelgen ink::tools_common)
ink_target_warnings(inkwell-levelgen)
