#pragma once
// Umbrella header for ink::timing (clocks, frame statistics, GPU pass times, fixed step).

#include <ink/timing/clock.hpp>
#include <ink/timing/duration_histogram.hpp>
#include <ink/timing/fixed_step.hpp>
#include <ink/timing/frame_stats.hpp>
#include <ink/timing/frame_summary.hpp>
#include <ink/timing/frame_timer.hpp>
#include <ink/timing/gpu_pass_times.hpp>
#include <ink/timing/rolling_window.hpp>
