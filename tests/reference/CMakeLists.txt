find_package(ZLIB REQUIRED)

add_library(edflow_golden_files STATIC golden_files.cpp)
target_link_libraries(edflow_golden_files PUBLIC edflow_common ZLIB::ZLIB PRIVATE edflow_warnings)
target_compile_definitions(edflow_golden_files PRIVATE EDFLOW_SHARED_DIR="${EDFLOW_SHARED_DIR}")

file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
edflow_add_test(reference_unit_tests SOURCES ${unit_sources} LIBS edflow_reference)
file(GLOB golden_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/golden_*_test.cpp)
edflow_add_test(reference_golden_tests SOURCES ${golden_sources}
                LIBS edflow_reference edflow_golden_files ZLIB::ZLIB edflow_platform)

# The command end to end: its rows must be byte-identical to the golden file.
if(TARGET edflow-vp)
  foreach(stream davis346_sample synthetic_square)
    add_test(NAME golden_command_${stream}
             COMMAND bash -c "set -o pipefail; $<TARGET_FILE:edflow-vp> golden --input ${EDFLOW_SHARED_DIR}/golden/${stream}.events.csv.gz --out ${CMAKE_CURRENT_BINARY_DIR}/${stream}.rows.csv > /dev/null && zcat ${EDFLOW_SHARED_DIR}/golden/${stream}.hls.csv.gz | cmp - ${CMAKE_CURRENT_BINARY_DIR}/${stream}.rows.csv")
    set_tests_properties(golden_command_${stream} PROPERTIES TIMEOUT 300)
  endforeach()
endif()

# From the original AEDAT 4.0 recording (through edflow_io) to the same rows.
if(TARGET edflow-vp AND EXISTS ${EDFLOW_SHARED_DIR}/data/davis346-sample.aedat4)
  add_test(NAME golden_command_aedat4_sample
           COMMAND bash -c "set -o pipefail; $<TARGET_FILE:edflow-vp> golden --input ${EDFLOW_SHARED_DIR}/data/davis346-sample.aedat4 --out ${CMAKE_CURRENT_BINARY_DIR}/aedat4_sample.rows.csv > /dev/null && zcat ${EDFLOW_SHARED_DIR}/golden/davis346_sample.hls.csv.gz | cmp - ${CMAKE_CURRENT_BINARY_DIR}/aedat4_sample.rows.csv")
  set_tests_properties(golden_command_aedat4_sample PROPERTIES TIMEOUT 300)
endif()
