# ink_assets: glTF 2.0 through tinygltf with Inkwell's own validation, PNG/JPEG through
# OpenImageIO, mesh processing, and the import of a scene into the ECS. Files are untrusted.
add_library(ink_assets
    src/accessor_reader.cpp
    src/data_uri.cpp
    src/diagnostics.cpp
    src/glb.cpp
    src/gltf_loader.cpp
    src/image_decoder.cpp
    src/inkwell_extras.cpp
    src/json_prepass.cpp
    src/material_builder.cpp
    src/mesh_builder.cpp
    src/mesh_processing.cpp
    src/node_builder.cpp
    src/safe_fs.cpp
    src/scene_import.cpp
    src/tinygltf_bridge.cpp
    src/validate_buffers.cpp
    src/validate_meshes.cpp
    src/validate_nodes.cpp)
add_library(ink::assets ALIAS ink_assets)
target_include_directories(ink_assets PUBLIC include)
target_link_libraries(ink_assets
    PUBLIC ink::core ink::scene glm::glm nlohmann_json::nlohmann_json
    PRIVATE TinyGLTF::TinyGLTF PkgConfig::OIIO)
ink_target_warnings(ink_assets)
