# Scenarios and sweeps (apps/sweep): resuming, file errors, expectations.
edflow_add_test(sweep_resume_test SOURCES sweep_resume_test.cpp LIBS edflow_test_support)
add_dependencies(sweep_resume_test edflow-vp)
# Every shipped scenario, short CI windows (scenarios/*.toml).
file(GLOB shipped_scenarios CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenarios/*.toml)
if(shipped_scenarios)
  add_test(NAME scenarios_shipped COMMAND ${CMAKE_BINARY_DIR}/edflow-vp scenario run -j 2
           --shared-dir ${EDFLOW_SHARED_DIR} ${shipped_scenarios})
  set_tests_properties(scenarios_shipped PROPERTIES TIMEOUT 300)
endif()
# Sweeps as a Slurm job array on a single-node cluster started by the test.
add_test(NAME sweep_slurm COMMAND ${CMAKE_SOURCE_DIR}/tests/slurm/slurm_sweep_test.sh
         ${CMAKE_BINARY_DIR}/edflow-vp ${EDFLOW_SHARED_DIR})
set_tests_properties(sweep_slurm PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
