# INK_SKIP: semicolon list of source folders (relative to the repo root, e.g.
# "framework/assets;tests/framework/assets") to leave out of the build; a developer aid for
# building one part while another is half-written. Empty for every real build.
set(INK_SKIP "" CACHE STRING "Source folders to leave out of the build (developer aid)")

# ink_add_subdir_unless_skipped(<dir>): add_subdirectory unless INK_SKIP names it.
function(ink_add_subdir_unless_skipped dir)
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/${dir})
    if(NOT rel IN_LIST INK_SKIP)
        add_subdirectory(${dir})
    endif()
endfunction()

# ink_add_subdirs(): adds every child folder of the current source dir that has a CMakeLists.txt.
macro(ink_add_subdirs)
    file(GLOB ink_children_ LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
         ${CMAKE_CURRENT_SOURCE_DIR}/*)
    list(SORT ink_children_)
    foreach(ink_child_ IN LISTS ink_children_)
        if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${ink_child_}/CMakeLists.txt)
            ink_add_subdir_unless_skipped(${ink_child_})
        endif()
    endforeach()
endmacro()
