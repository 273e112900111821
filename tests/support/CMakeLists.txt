# Shared test helpers (GPU fixture, image checks).
add_library(ink_test_support INTERFACE)
add_library(ink::test_support ALIAS ink_test_support)
target_include_directories(ink_test_support INTERFACE include)
target_link_libraries(ink_test_support INTERFACE ink::gpu Vulkan::Vulkan GTest::gtest)
