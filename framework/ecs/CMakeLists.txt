# ink_ecs: sparse-set entity-component storage, views with exclusion and change filters,
# resources, events, hooks, change ticks and the stage scheduler. Depends only on ink::core.
add_library(ink_ecs
    src/pool.cpp
    src/schedule.cpp
    src/world.cpp)
add_library(ink::ecs ALIAS ink_ecs)
target_include_directories(ink_ecs PUBLIC include)
target_link_libraries(ink_ecs PUBLIC ink::core)
ink_target_warnings(ink_ecs)
