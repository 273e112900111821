include(testing)

# Tests mirror the source tree. Each folder with a CMakeLists.txt adds its own executables.
set(INK_TEST_DIRS
    framework/core framework/ecs framework/scene framework/timing framework/platform
    framework/gpu framework/assets framework/render framework/app
    styles tools game gpu bench)
foreach(dir IN LISTS INK_TEST_DIRS)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
    endif()
endforeach()
