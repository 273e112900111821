# Tests of ink::render: the HUD's text and the FrameProfiler's bookkeeping on the CPU; the HUD,
# GPU pass timing and a window frame on lavapipe with validation on.
ink_add_test(render_unit_tests
    SOURCES frame_profiler_test.cpp hud_text_test.cpp
    LIBS ink::render
    LABELS unit)

ink_add_test(render_gpu_tests
    SOURCES gpu_timing_test.cpp hud_test.cpp light_layout_test.cpp pass_list_test.cpp
    LIBS ink::render ink::styles ink::tools_common ink::test_support
    LABELS gpu
    TIMEOUT 600)

ink_add_test(render_window_tests
    SOURCES hud_window_test.cpp
    LIBS ink::platform ink::render ink::styles ink::test_support
    LABELS window
    TIMEOUT 300)
