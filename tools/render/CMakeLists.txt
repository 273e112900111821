add_executable(inkwell-render main.cpp)
target_link_libraries(inkwell-render PRIVATE ink::app ink::tools_common)
ink_target_warnings(inkwell-render)
