# ink_app: the App, its phases and the frame loop (windowed or headless).
add_library(ink_app src/app.cpp src/level.cpp src/model_scene.cpp)
add_library(ink::app ALIAS ink_app)
target_include_directories(ink_app PUBLIC include)
target_link_libraries(ink_app PUBLIC ink::core ink::ecs ink::scene ink::timing ink::platform
                                     ink::gpu ink::render ink::assets
                              PRIVATE nlohmann_json::nlohmann_json)
ink_target_warnings(ink_app)
