edflow_add_test(retime_work_trace_test SOURCES work_trace_test.cpp LIBS edflow_retime)
if(EXISTS ${EDFLOW_SHARED_DIR}/data/davis346-sample.aedat4)
  add_test(NAME retime_equivalence
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/retime_equivalence.py ${CMAKE_BINARY_DIR}/edflow-vp
                   ${EDFLOW_SHARED_DIR}/data)
  set_tests_properties(retime_equivalence PROPERTIES TIMEOUT 300 LABELS "retime")
endif()
if(EXISTS ${EDFLOW_SHARED_DIR}/data/davis346-sample.aedat4)
  add_test(NAME retime_trace_size
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/trace_size.py ${CMAKE_BINARY_DIR}/edflow-vp ${EDFLOW_SHARED_DIR}/data)
  set_tests_properties(retime_trace_size PROPERTIES TIMEOUT 120 LABELS "retime")
endif()
