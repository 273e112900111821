ink_add_bench(bench-styles SOURCES bench_styles.cpp LIBS ink::app ink::styles)
