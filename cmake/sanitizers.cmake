option(INK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(INK_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                        -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

# The fuzz preset: every library instrumented for libFuzzer's coverage, with ASan + UBSan; the
# fuzz target itself links -fsanitize=fuzzer (tests/fuzz).
if(INK_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "INK_FUZZ needs clang (the fuzz preset sets it)")
    endif()
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                        -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()
