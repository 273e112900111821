# Compiles GLSL to SPIR-V at build time with glslangValidator. A shader error fails the build
# with glslang's file:line message. Includes are tracked through glslang's depfile output.
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# ink_add_shaders(<target> SOURCES a.vert b.frag ... [INCLUDE_DIRS dir ...])
# Writes ${INK_SHADER_DIR}/<name>.spv for each source (e.g. cel.frag -> cel.frag.spv) and installs
# it into <prefix>/share/inkwell/shaders, unless the shader belongs to a test (under tests/).
function(ink_add_shaders target)
    cmake_parse_arguments(ARG "" "" "SOURCES;INCLUDE_DIRS" ${ARGN})
    set(outputs)
    set(include_flags -I${PROJECT_SOURCE_DIR}/styles/common)
    foreach(dir IN LISTS ARG_INCLUDE_DIRS)
        list(APPEND include_flags -I${dir})
    endforeach()
    foreach(src IN LISTS ARG_SOURCES)
        get_filename_component(abs ${src} ABSOLUTE)
        get_filename_component(name ${src} NAME)
        set(out ${INK_SHADER_DIR}/${name}.spv)
        add_custom_command(
            OUTPUT ${out}
            COMMAND ${CMAKE_COMMAND} -E make_directory ${INK_SHADER_DIR}
            COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.3 ${include_flags}
                    --depfile ${out}.d -o ${out} ${abs}
            DEPENDS ${abs}
            DEPFILE ${out}.d
            COMMENT "glslang ${name}"
            VERBATIM)
        list(APPEND outputs ${out})
    endforeach()
    add_custom_target(${target} ALL DEPENDS ${outputs})
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
    if(NOT rel MATCHES "^tests(/|$)")
        install(FILES ${outputs} DESTINATION ${INK_INSTALL_DATADIR}/shaders)
    endif()
endfunction()
