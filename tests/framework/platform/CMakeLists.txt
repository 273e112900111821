ink_add_test(window_tests
    SOURCES window_test.cpp
    LIBS ink::platform ink::render ink::styles ink::gpu Vulkan::Vulkan
    LABELS window
    TIMEOUT 300)
