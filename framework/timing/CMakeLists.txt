# ink_timing: clocks, frame statistics, GPU pass-time statistics (from raw timestamp ticks),
# the fixed-step accumulator and their JSON export. Depends only on ink::core (and
# nlohmann_json for export); the Vulkan query pools live in framework/gpu.
add_library(ink_timing
    src/clock.cpp
    src/duration_histogram.cpp
    src/export.cpp
    src/fixed_step.cpp
    src/frame_stats.cpp
    src/frame_summary.cpp
    src/frame_timer.cpp
    src/gpu_pass_times.cpp
    src/rolling_window.cpp)
add_library(ink::timing ALIAS ink_timing)
target_include_directories(ink_timing PUBLIC include)
target_link_libraries(ink_timing PUBLIC ink::core nlohmann_json::nlohmann_json)
ink_target_warnings(ink_timing)
