# ink_scene: the framework's components (components.hpp, mesh_data.hpp), the entity hierarchy
# and transform propagation on top of the ECS.
add_library(ink_scene
    src/hierarchy.cpp
    src/transform_system.cpp)
add_library(ink::scene ALIAS ink_scene)
target_include_directories(ink_scene PUBLIC include)
target_link_libraries(ink_scene PUBLIC ink::core ink::ecs glm::glm)
ink_target_warnings(ink_scene)
