# ink_tam: Tonal Art Map generation and loading (used by the engine for its default TAMs);
# inkwell-tam: the command-line generator.
add_library(ink_tam
    src/canvas.cpp
    src/generator.cpp
    src/image.cpp
    src/style.cpp
    src/tam_io.cpp)
add_library(ink::tam ALIAS ink_tam)
target_include_directories(ink_tam PUBLIC include)
target_link_libraries(ink_tam
    PUBLIC ink::core
    PRIVATE PkgConfig::OIIO nlohmann_json::nlohmann_json Threads::Threads)
ink_target_warnings(ink_tam)

add_executable(inkwell-tam src/main.cpp)
target_link_libraries(inkwell-tam PRIVATE ink::tam ink::tools_common)
ink_target_warnings(inkwell-tam)
