# Tests of styles/: the colour-math reference (common/), the cel GPU tests (cel/), and here the
# presets, the one style parser and the style programs' pipeline descriptions.
ink_add_test(style_preset_tests
    SOURCES style_preset_test.cpp
    LIBS ink::styles
    LABELS unit)

ink_add_test(style_program_tests
    SOURCES style_program_test.cpp
    LIBS ink::styles
    LABELS unit)

ink_add_subdirs()
