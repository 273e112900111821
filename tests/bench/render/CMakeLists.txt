ink_add_bench(bench-render SOURCES bench_render.cpp LIBS ink::render ink::styles)
