# The sample walkable level: inkwell-game (docs/game.md). The simulation (collision world,
# character controller, input scripts, traces) is a library without GPU or window, so tests and
# the capture tool link it alone; the game with the App is a second library.

add_library(ink_game_sim STATIC
    src/collision_world.cpp
    src/controller.cpp
    src/input_script.cpp
    src/level_geometry.cpp
    src/simulation.cpp
    src/trace.cpp)
add_library(ink::game_sim ALIAS ink_game_sim)
target_include_directories(ink_game_sim PUBLIC src)
target_link_libraries(ink_game_sim PUBLIC ink::core ink::assets glm::glm
                                   PRIVATE PkgConfig::BULLET nlohmann_json::nlohmann_json)
ink_target_warnings(ink_game_sim)

add_library(ink_game STATIC src/game_app.cpp src/game_inputs.cpp src/param_panel.cpp src/pick.cpp
                            src/style_override.cpp)
add_library(ink::game ALIAS ink_game)
target_include_directories(ink_game PUBLIC src)
target_link_libraries(ink_game PUBLIC ink::game_sim ink::app ink::styles ink::tools_common)
ink_target_warnings(ink_game)

add_executable(inkwell-game src/main.cpp)
target_link_libraries(inkwell-game PRIVATE ink::game)
ink_target_warnings(inkwell-game)
