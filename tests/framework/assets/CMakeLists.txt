# Asset tests. `unit`: everything built from files the tests generate. `loader`: the corpora
# under ../shared/corpus/ and /usr/share/assimp/models/glTF2/, each file in a child process.
ink_add_test(assets_tests
    SOURCES
        geometry_test.cpp
        image_decoder_test.cpp
        limits_test.cpp
        materials_test.cpp
        mesh_processing_test.cpp
        scene_import_test.cpp
        security_test.cpp
        validation_test.cpp
    LIBS ink::assets ink::test_gltf ink::test_corpus nlohmann_json::nlohmann_json PkgConfig::OIIO
    LABELS unit
    TIMEOUT 300)
# White-box tests call the tinygltf bridge directly to prove its exception guard.
target_include_directories(assets_tests PRIVATE ${PROJECT_SOURCE_DIR}/framework/assets/src)

# Node extras read through the application's style library (the built-in styles).
ink_add_test(assets_extras_tests
    SOURCES extras_test.cpp
    LIBS ink::app ink::styles ink::test_gltf nlohmann_json::nlohmann_json PkgConfig::OIIO
    LABELS unit)

# One child process per corpus file (fork), so these run alone in their own executable.
ink_add_test(assets_corpus_tests
    SOURCES corpus_test.cpp
    LIBS ink::assets ink::test_corpus nlohmann_json::nlohmann_json
    LABELS loader
    TIMEOUT 900)
