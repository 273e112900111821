# The installed Inkwell package (docs/install.md), after CMake's "Importing and Exporting Guide":
# GNUInstallDirs, one export set with the namespace Inkwell::, a relocatable InkwellConfig.cmake
# and a version file. Nothing here needs an edit when a module, style, tool or shader is added:
#   - every library defined under framework/, styles/ or tools/ is installed and exported as
#     Inkwell::<name without ink_> (set the target property INK_INSTALL to OFF to keep one out);
#     its public include/ folders are installed as headers;
#   - every executable named inkwell-* under tools/ is installed into bin/ (and exported);
#   - ink_add_shaders() installs the SPIR-V it writes (except for shaders under tests/);
#   - assets/ is installed as a whole;
#   - a dependency found with ink_find_package() / ink_pkg_check_modules() is found again by
#     InkwellConfig.cmake for the package's users.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# <prefix>/share/inkwell holds shaders/ and assets/; the package's CMake files sit in
# <prefix>/lib/cmake/Inkwell.
set(INK_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/inkwell)
set(INK_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/Inkwell)
foreach(dir BINDIR DATADIR LIBDIR INCLUDEDIR)
    if(IS_ABSOLUTE "${CMAKE_INSTALL_${dir}}")
        message(FATAL_ERROR "CMAKE_INSTALL_${dir} must be relative to the prefix (the package is "
                            "relocatable), got ${CMAKE_INSTALL_${dir}}")
    endif()
endforeach()
# How an executable in bin/ reaches the data folder; the build tree is laid out the same way
# (build/bin next to build/share/inkwell), so build-tree and installed tools find their data alike.
file(RELATIVE_PATH INK_EXE_TO_DATA_DIR /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${INK_INSTALL_DATADIR})
set(INK_BUILD_DATA_DIR ${CMAKE_BINARY_DIR}/${INK_INSTALL_DATADIR})

# ink_find_package(<find_package arguments>): find_package(... REQUIRED), and the same
# find_dependency() in InkwellConfig.cmake. Use it for what an exported target links, even
# PRIVATE: a static library's private dependencies are its users' link dependencies.
macro(ink_find_package)
    find_package(${ARGN} REQUIRED)
    string(REPLACE ";" " " ink_args_ "${ARGN}")
    set_property(GLOBAL APPEND_STRING PROPERTY INK_CONFIG_DEPENDENCIES
                 "find_dependency(${ink_args_})\n")
endmacro()

# ink_pkg_check_modules(<prefix> <module>): the pkg-config module as PkgConfig::<prefix>, here and
# for the package's users.
macro(ink_pkg_check_modules prefix module)
    pkg_check_modules(${prefix} REQUIRED IMPORTED_TARGET ${module})
    set_property(GLOBAL APPEND_STRING PROPERTY INK_CONFIG_DEPENDENCIES
                 "ink_pkg_dependency_(${prefix} ${module})\n")
endmacro()

# The targets defined in `dir` and below, into the global property INK_PACKAGE_CANDIDATES.
function(ink_collect_targets_ dir)
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    set_property(GLOBAL APPEND PROPERTY INK_PACKAGE_CANDIDATES ${targets})
    get_property(children DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
    foreach(child IN LISTS children)
        ink_collect_targets_(${child})
    endforeach()
endfunction()

# A library's interface include folders: build-tree paths only in the build tree, the installed
# include/ for the package. Its include/ folders are installed.
function(ink_install_headers_ target)
    get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
    if(NOT dirs)
        return()
    endif()
    set(rewritten)
    set(installed OFF)
    foreach(dir IN LISTS dirs)
        if(dir MATCHES "\\$<" OR NOT IS_ABSOLUTE "${dir}")
            list(APPEND rewritten "${dir}")
            continue()
        endif()
        list(APPEND rewritten "$<BUILD_INTERFACE:${dir}>")
        get_filename_component(leaf ${dir} NAME)
        if(leaf STREQUAL "include")
            get_property(done GLOBAL PROPERTY INK_INSTALLED_HEADER_DIRS)
            if(NOT dir IN_LIST done)
                install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
                set_property(GLOBAL APPEND PROPERTY INK_INSTALLED_HEADER_DIRS ${dir})
            endif()
            set(installed ON)
        endif()
    endforeach()
    if(installed)
        list(APPEND rewritten "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
    endif()
    set_property(TARGET ${target} PROPERTY INTERFACE_INCLUDE_DIRECTORIES "${rewritten}")
endfunction()

# ink_install_package(): call once, at the end of the top-level CMakeLists.txt.
function(ink_install_package)
    get_property(targets DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTY BUILDSYSTEM_TARGETS)
    set_property(GLOBAL PROPERTY INK_PACKAGE_CANDIDATES ${targets})
    foreach(dir framework styles tools)
        if(EXISTS ${PROJECT_SOURCE_DIR}/${dir}/CMakeLists.txt)
            ink_collect_targets_(${PROJECT_SOURCE_DIR}/${dir})
        endif()
    endforeach()
    get_property(targets GLOBAL PROPERTY INK_PACKAGE_CANDIDATES)
    set(exported)
    foreach(target IN LISTS targets)
        get_target_property(type ${target} TYPE)
        get_target_property(wanted ${target} INK_INSTALL)
        if(wanted STREQUAL "wanted-NOTFOUND")
            set(wanted ON)
        endif()
        if(NOT wanted)
            continue()
        endif()
        if(type MATCHES "^(STATIC|SHARED|INTERFACE)_LIBRARY$")
            get_target_property(export_name ${target} EXPORT_NAME)
            if(NOT export_name)
                string(REGEX REPLACE "^ink_" "" export_name ${target})
                set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
            endif()
            ink_install_headers_(${target})
            list(APPEND exported ${target})
        elseif(type STREQUAL "EXECUTABLE" AND target MATCHES "^inkwell-")
            list(APPEND exported ${target})
        endif()
    endforeach()
    install(TARGETS ${exported} EXPORT InkwellTargets
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
            LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
            RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    install(EXPORT InkwellTargets NAMESPACE Inkwell:: DESTINATION ${INK_INSTALL_CMAKEDIR})

    install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/ DESTINATION ${INK_INSTALL_DATADIR}/assets)

    get_property(INK_CONFIG_DEPENDENCIES GLOBAL PROPERTY INK_CONFIG_DEPENDENCIES)
    set(dir ${PROJECT_BINARY_DIR}/package)
    configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/InkwellConfig.cmake.in
                                  ${dir}/InkwellConfig.cmake
                                  INSTALL_DESTINATION ${INK_INSTALL_CMAKEDIR}
                                  PATH_VARS INK_INSTALL_DATADIR)
    # 0.x: a minor version may change the API, so only the same major.minor is compatible.
    write_basic_package_version_file(${dir}/InkwellConfigVersion.cmake
                                     VERSION ${PROJECT_VERSION}
                                     COMPATIBILITY SameMinorVersion)
    install(FILES ${dir}/InkwellConfig.cmake ${dir}/InkwellConfigVersion.cmake
            DESTINATION ${INK_INSTALL_CMAKEDIR})
    # ink_target_warnings(): the framework's warning flags, for the package's users too.
    install(FILES ${PROJECT_SOURCE_DIR}/cmake/warnings.cmake DESTINATION ${INK_INSTALL_CMAKEDIR}
            RENAME InkwellWarnings.cmake)
endfunction()
