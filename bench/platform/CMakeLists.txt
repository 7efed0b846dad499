# End-to-end speed of the virtual camera (issue 8): build/bench/bench_platform
# [--json out.json] [--quick]. Every platform run is a child `edflow-vp`
# process (one SystemC elaboration per process), measured by its own user +
# system CPU time and peak RSS (wait4). Not part of `bench`/CI: the full run
# takes minutes; tests/ runs only `--quick`-sized behaviour checks.
add_executable(bench_platform bench_platform.cpp bench_inputs.cpp bench_kernels.cpp)
target_link_libraries(bench_platform PRIVATE edflow_io edflow_reference fmt::fmt
                      nlohmann_json::nlohmann_json edflow_warnings)
target_include_directories(bench_platform PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(bench_platform PRIVATE EDFLOW_SHARED_DIR="${EDFLOW_SHARED_DIR}"
                           EDFLOW_VP_PATH="$<TARGET_FILE:edflow-vp>")
add_dependencies(bench_platform edflow-vp)
set_target_properties(bench_platform PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
