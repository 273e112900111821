ink_add_test(core_tests SOURCES result_test.cpp LIBS ink::core LABELS unit)
