# bench-ecs: Google Benchmark figures for the ECS (docs/perf.md); built, not run by ctest.
if(INK_BUILD_BENCHMARKS)
    ink_add_bench(bench-ecs SOURCES bench_ecs.cpp bench_propagate.cpp LIBS ink::ecs ink::scene)
endif()
