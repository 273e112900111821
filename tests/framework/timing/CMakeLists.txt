ink_add_test(timing_tests
    SOURCES
        clock_test.cpp
        duration_histogram_test.cpp
        export_test.cpp
        fixed_step_test.cpp
        frame_stats_test.cpp
        frame_timer_test.cpp
        gpu_pass_times_test.cpp
        rolling_window_test.cpp
    LIBS ink::timing
    LABELS unit
    TIMEOUT 120)
