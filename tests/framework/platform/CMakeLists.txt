ink_add_test(window_tests
    SOURCES window_test.cpp
    LIBS ink::platform ink::render ink::styles ink::test_support
    LABELS window
    TIMEOUT 300)
