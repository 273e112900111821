add_executable(inkwell-render main.cpp)
target_link_libraries(inkwell-render PRIVATE ink::render ink::styles ink::tools_common)
ink_target_warnings(inkwell-render)
