#pragma once
// glibc malloc tuning for lavapipe. With the default thresholds lavapipe's large per-frame
// allocations are served by fresh mmap pages and freed back to the kernel, and the page faults
// make a 1280x720 frame about 3x slower. Raising the thresholds keeps those pages in the heap.

namespace ink {

/// Raises M_MMAP_THRESHOLD and M_TRIM_THRESHOLD; call once at start-up before any Vulkan
/// instance exists. INK_MALLOC_TUNING=0 turns it off (to measure the difference).
/// Returns whether tuning is on.
bool tune_malloc();

/// Whether tune_malloc() applied the tuning in this process.
bool malloc_tuned();

} // namespace ink
