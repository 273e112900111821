ink_add_test(core_tests SOURCES result_test.cpp paths_test.cpp LIBS ink::core LABELS unit)

# As a program built against the installed package sees paths.hpp (cmake/InkwellConfig.cmake.in).
ink_add_test(core_package_paths_tests SOURCES paths_package_test.cpp LIBS ink::core LABELS unit)
target_compile_definitions(core_package_paths_tests
    PRIVATE INK_PACKAGE_DATA_DIR="/pkg/prefix/share/inkwell")
