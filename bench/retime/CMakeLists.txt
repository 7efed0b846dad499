edflow_add_bench(bench_retime SOURCES bench_retime.cpp LIBS edflow_retime edflow_platform)
# Without EDFLOW_WORK_TRACE it records demo01's trace with the built edflow-vp first.
target_compile_definitions(bench_retime PRIVATE EDFLOW_VP="$<TARGET_FILE:edflow-vp>")
add_dependencies(bench_retime edflow-vp)
