ink_add_test(gpu_unit_tests
    SOURCES range_allocator_test.cpp retire_list_test.cpp
    LIBS ink::gpu
    LABELS unit)

ink_add_test(gpu_device_tests
    SOURCES device_test.cpp
    LIBS ink::gpu ink::test_support Vulkan::Vulkan
    LABELS gpu
    TIMEOUT 300)
ink_add_shaders(gpu_test_shaders SOURCES
    shaders/test_fullscreen.vert shaders/test_color.frag shaders/test_texture.frag
    shaders/test_object.frag)
add_dependencies(gpu_device_tests gpu_test_shaders)
target_compile_options(gpu_device_tests PRIVATE -Wno-missing-field-initializers)
