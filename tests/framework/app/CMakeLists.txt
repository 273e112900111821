ink_add_test(app_tests SOURCES app_test.cpp LIBS ink::app ink::gpu Vulkan::Vulkan LABELS gpu
             TIMEOUT 300)
