ink_add_test(app_tests
    SOURCES app_test.cpp gltf_render_test.cpp
    LIBS ink::app ink::styles ink::gpu ink::test_gltf Vulkan::Vulkan nlohmann_json::nlohmann_json
    LABELS gpu
    TIMEOUT 300)

# Long-run memory: label `soak` (ctest -L soak); 20,000 frames of the demo level at 64 x 64,
# about two minutes on lavapipe.
ink_add_test(app_soak_tests
    SOURCES soak_test.cpp
    LIBS ink::app ink::styles ink::gpu
    LABELS soak
    TIMEOUT 900)

# The windowed App under resizes, minimise/restore and a close mid-frame (Xvfb; label window).
ink_add_test(app_window_tests
    SOURCES swapchain_test.cpp
    LIBS ink::app ink::styles ink::gpu ink::platform ink::test_support
    LABELS window
    TIMEOUT 600)
