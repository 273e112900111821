include(GoogleTest)
find_package(GTest REQUIRED)

# Output that fails any test whatever its exit code (issue 13; docs/testing.md): a sanitizer
# report, a failed INK_CHECK / INK_ASSERT (framework/core/src/check.cpp) or C assert(), and a
# Vulkan validation message (framework/gpu/src/context.cpp logs them as "E [vk] " / "W [vk] ").
# One regex with alternatives and no backslashes: gtest_discover_tests' PROPERTIES would split a
# list and re-escape backslashes. tests/support/log_probe.cpp proves each alternative matches.
set(INK_TEST_FAIL_REGEX
    "ERROR: AddressSanitizer|ERROR: LeakSanitizer|ERROR: UndefinedBehaviorSanitizer|SUMMARY: [A-Za-z]+Sanitizer|: runtime error: |: check failed: |Assertion `.*' failed|[EW] [[]vk[]] ")

# ink_add_test(<name> SOURCES ... LIBS ... [LABEL unit|loader|gpu|window|tool] [TIMEOUT s])
# One GoogleTest executable; each TEST becomes a ctest entry carrying the label:
#   unit   CPU only, fast          loader  reads the glTF corpora
#   soak   long runs (memory stays flat)
#   gpu    renders on lavapipe     window  opens a window (Xvfb)
#   tool   runs a built executable end to end (GPU)
# One label per executable: gtest_discover_tests cannot carry a list-valued property.
function(ink_add_test name)
    cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
    if(NOT ARG_TIMEOUT)
        set(ARG_TIMEOUT 300)
    endif()
    if(NOT ARG_LABELS)
        set(ARG_LABELS unit)
    endif()
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
        INK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        INK_BINARY_DIR="${PROJECT_BINARY_DIR}")
    ink_target_warnings(${name})
    list(LENGTH ARG_LABELS label_count)
    if(NOT label_count EQUAL 1)
        message(FATAL_ERROR "ink_add_test(${name}): exactly one label, got '${ARG_LABELS}'")
    endif()
    set(lock)
    if(ARG_LABELS STREQUAL "window")
        # One X display (xvfb-run) and one window manager for all: window tests take turns.
        set(lock RESOURCE_LOCK x_display)
    endif()
    gtest_discover_tests(${name}
        DISCOVERY_TIMEOUT 120
        PROPERTIES LABELS ${ARG_LABELS} TIMEOUT ${ARG_TIMEOUT}
                   ENVIRONMENT "INK_SHADER_DIR=${INK_SHADER_DIR}"
                   FAIL_REGULAR_EXPRESSION "${INK_TEST_FAIL_REGEX}" ${lock})
endfunction()

# ink_add_bench(<name> SOURCES ... LIBS ...): a Google Benchmark executable in build/bin,
# built by default and not run by ctest.
function(ink_add_bench name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    find_package(benchmark REQUIRED)
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
    target_compile_definitions(${name} PRIVATE
        INK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        INK_BINARY_DIR="${PROJECT_BINARY_DIR}")
    ink_target_warnings(${name})
endfunction()
