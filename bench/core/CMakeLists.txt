edflow_add_bench(bench_core SOURCES bench_core.cpp LIBS edflow_sim edflow_test_support)
