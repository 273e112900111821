# ink_add_subdirs(): adds every child folder of the current source dir that has a CMakeLists.txt.
macro(ink_add_subdirs)
    file(GLOB ink_children_ LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
         ${CMAKE_CURRENT_SOURCE_DIR}/*)
    list(SORT ink_children_)
    foreach(ink_child_ IN LISTS ink_children_)
        if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${ink_child_}/CMakeLists.txt)
            add_subdirectory(${ink_child_})
        endif()
    endforeach()
endmacro()
