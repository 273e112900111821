ink_add_test(tools_common_tests SOURCES cli_test.cpp LIBS ink::tools_common LABELS unit)
