edflow_add_bench(bench_retime SOURCES bench_retime.cpp LIBS edflow_retime)
