ink_add_test(style_color_math_tests
    SOURCES color_math_test.cpp
    LIBS ink::style_data
    LABELS unit)
