# One CMake library per module; dependencies point down (see docs/architecture in DESIGN.md):
# core <- ecs <- scene <- render <- app, core <- timing, core <- platform, core <- gpu <- render,
# assets -> scene, gpu.
foreach(module core ecs timing platform gpu scene assets render app)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
        ink_add_subdir_unless_skipped(${module})
    endif()
endforeach()
