edflow_add_test(test_power SOURCES test_profile.cpp test_resources.cpp test_estimator.cpp test_stream_fifos.cpp
                LIBS edflow_power)
target_compile_definitions(test_power PRIVATE EDFLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# End to end through the command line (a process per run: one elaboration each).
edflow_add_test(test_run_power SOURCES test_run_power.cpp LIBS edflow_test_support)
add_dependencies(test_run_power edflow-vp)
# Every parameter of the camera's tree against its hardware flag.
edflow_add_test(power_param_walk_test SOURCES param_walk_test.cpp LIBS edflow_power edflow_platform)
# One AXI4-Lite transaction, one priced access; every profile action counted.
edflow_add_test(power_register_access_test SOURCES register_access_test.cpp LIBS edflow_test_support)
add_dependencies(power_register_access_test edflow-vp)
