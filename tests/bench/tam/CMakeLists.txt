if(INK_BUILD_BENCHMARKS)
    ink_add_bench(bench-tam SOURCES bench_tam.cpp LIBS ink::tam)
endif()
