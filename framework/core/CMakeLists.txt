add_library(ink_core
    src/check.cpp
    src/json_reader.cpp
    src/log.cpp
    src/malloc_tuning.cpp
    src/paths.cpp)
add_library(ink::core ALIAS ink_core)
target_include_directories(ink_core PUBLIC include)
target_link_libraries(ink_core PUBLIC spdlog::spdlog Threads::Threads nlohmann_json::nlohmann_json glm::glm)
# A relative path only: the library bakes in no folder of this machine (docs/install.md).
target_compile_definitions(ink_core PRIVATE INK_EXE_TO_DATA_DIR="${INK_EXE_TO_DATA_DIR}")
ink_target_warnings(ink_core)
