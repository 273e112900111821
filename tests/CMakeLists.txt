include(testing)
# Tests mirror the source tree; every folder with a CMakeLists.txt adds its own executables.
ink_add_subdirs()
