# Warnings are errors for project code; third-party headers come in as SYSTEM includes.
# -Wno-restrict: GCC 12 reports false positives inside std::string concatenation at -O3
# (GCC bug 105329).
function(ink_target_warnings target)
    target_compile_options(${target} PRIVATE
        -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align
        -Woverloaded-virtual -Wformat=2 -Wimplicit-fallthrough -Werror)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
        target_compile_options(${target} PRIVATE -Wno-restrict)
    endif()
    # GCC's flow analysis sees through ASan's instrumentation badly and reports
    # -Wmaybe-uninitialized inside libstdc++ (std::regex, std::function); its manual warns of this.
    if(INK_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
        target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
    endif()
endfunction()
