ink_add_test(app_tests
    SOURCES app_test.cpp
    LIBS ink::app ink::styles ink::gpu Vulkan::Vulkan nlohmann_json::nlohmann_json
    LABELS gpu
    TIMEOUT 300)
