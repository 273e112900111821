# Compiles GLSL to SPIR-V at build time with glslangValidator. A shader error fails the build
# with glslang's file:line message. Includes are tracked through glslang's depfile output.
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# ink_add_shaders(<target> SOURCES a.vert b.frag ... [VARIED src@bits ...] [INCLUDE_DIRS dir ...])
# Writes ${INK_SHADER_DIR}/<name>.spv for each source (e.g. cel.frag -> cel.frag.spv) and installs
# it into <prefix>/share/inkwell/shaders, unless the shader belongs to a test (under tests/).
# A VARIED entry (e.g. cel/cel.frag@4) is also built once per set of optional varyings that
# includes the given bits (styles/common/varyings.glsl, render::SurfaceVaryings): <name>.v<N>.spv
# with INK_VARYINGS=N, for every N below 15 (all four bits is <name>.spv itself).
function(ink_add_shaders target)
    cmake_parse_arguments(ARG "" "" "SOURCES;VARIED;INCLUDE_DIRS" ${ARGN})
    set(outputs)
    set(include_flags -I${PROJECT_SOURCE_DIR}/styles/common)
    foreach(dir IN LISTS ARG_INCLUDE_DIRS)
        list(APPEND include_flags -I${dir})
    endforeach()
    set(builds)
    foreach(src IN LISTS ARG_SOURCES)
        list(APPEND builds "${src}@")
    endforeach()
    foreach(entry IN LISTS ARG_VARIED)
        if(NOT entry MATCHES "^[^@]+@[0-9]+$")
            message(FATAL_ERROR "ink_add_shaders: VARIED ${entry}: want <source>@<bits>")
        endif()
        string(REPLACE "@" ";" parts ${entry})
        list(GET parts 0 src)
        list(GET parts 1 required)
        foreach(vset RANGE 14)
            math(EXPR kept "${vset} & ${required}")
            if(kept EQUAL required)
                list(APPEND builds "${src}@${vset}")
            endif()
        endforeach()
    endforeach()
    foreach(build IN LISTS builds)
        string(REPLACE "@" ";" parts "${build}")
        list(GET parts 0 src)
        list(LENGTH parts n)
        set(vset "")
        if(n GREATER 1)
            list(GET parts 1 vset)
        endif()
        get_filename_component(abs ${src} ABSOLUTE)
        get_filename_component(name ${src} NAME)
        if(vset STREQUAL "")
            set(out_name ${name}.spv)
            set(defines)
        else()
            set(out_name ${name}.v${vset}.spv)
            set(defines -DINK_VARYINGS=${vset})
        endif()
        set(out ${INK_SHADER_DIR}/${out_name})
        add_custom_command(
            OUTPUT ${out}
            COMMAND ${CMAKE_COMMAND} -E make_directory ${INK_SHADER_DIR}
            COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.3 ${include_flags} ${defines}
                    --depfile ${out}.d -o ${out} ${abs}
            DEPENDS ${abs}
            DEPFILE ${out}.d
            COMMENT "glslang ${out_name}"
            VERBATIM)
        list(APPEND outputs ${out})
    endforeach()
    add_custom_target(${target} ALL DEPENDS ${outputs})
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
    if(NOT rel MATCHES "^tests(/|$)")
        install(FILES ${outputs} DESTINATION ${INK_INSTALL_DATADIR}/shaders)
    endif()
endfunction()
