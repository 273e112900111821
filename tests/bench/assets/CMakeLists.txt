# bench-assets: glTF load time and peak heap for the corpus's largest models
# (docs/perf.md); built, not run by ctest.
if(INK_BUILD_BENCHMARKS)
    ink_add_bench(bench-assets SOURCES bench_assets.cpp LIBS ink::assets TinyGLTF::TinyGLTF)
endif()
