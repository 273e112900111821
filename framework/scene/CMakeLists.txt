# ink_scene: the framework's components (header-only for now; hierarchy and transform
# propagation join it with the ECS).
add_library(ink_scene INTERFACE)
add_library(ink::scene ALIAS ink_scene)
target_include_directories(ink_scene INTERFACE include)
target_link_libraries(ink_scene INTERFACE ink::core glm::glm)
