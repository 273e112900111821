ink_add_bench(bench-render SOURCES bench_render.cpp bench_floor.cpp
              LIBS ink::app ink::render ink::styles ink::tools_common)
# The same frames without Google Benchmark, for callgrind and for scripts/bench-floor's CSV.
ink_add_bench(floor-frames SOURCES floor_frames.cpp bench_floor.cpp LIBS ink::app ink::styles)
# Only the libraries it calls into: OpenImageIO pulls in libhwy, whose start-up code uses an
# instruction valgrind 3.19 rejects, and this tool must run under callgrind.
target_link_options(floor-frames PRIVATE -Wl,--as-needed)
