# libFuzzer targets (docs/fuzzing.md): one per input a user or a client
# hands the tool. Built only with -DEDFLOW_FUZZ=ON (fuzz/sanitize.cmake).
if(NOT EDFLOW_FUZZ)
  return()
endif()

add_library(edflow_fuzz_input STATIC fuzz_input.cpp)
add_custom_target(edflow_fuzzers)

# edflow_add_fuzzer(NAME SOURCES... LIBS... [DEFINES...])
function(edflow_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS;DEFINES" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_link_libraries(${name} PRIVATE ${F_LIBS} edflow_fuzz_input edflow_warnings)
  target_compile_definitions(${name} PRIVATE ${F_DEFINES})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(edflow_fuzzers ${name})
endfunction()

# One reader per format, by the name the command line uses; "auto": the
# detection `run --input` does. HDF5 is apart (docs/fuzzing.md: libhdf5
# itself is not instrumented and over-reads on mutated files).
foreach(format aedat2 aedat3 aedat4 txt csv evt2 evt3 dat hdf5 auto)
  edflow_add_fuzzer(fuzz_reader_${format} SOURCES reader_fuzzer.cpp LIBS edflow_io
                    DEFINES EDFLOW_FUZZ_FORMAT="${format}")
endforeach()

edflow_add_fuzzer(fuzz_toml_config SOURCES toml_config_fuzzer.cpp
                  LIBS edflow_platform tomlplusplus::tomlplusplus)
edflow_add_fuzzer(fuzz_console_script SOURCES console_script_fuzzer.cpp LIBS edflow_platform)
edflow_add_fuzzer(fuzz_usb_control SOURCES usb_control_fuzzer.cpp LIBS edflow_platform)
edflow_add_fuzzer(fuzz_bridge_line SOURCES bridge_line_fuzzer.cpp LIBS edflow_platform)
# The work trace's reader (retime/work_trace.h): whole files, and block
# payloads the target frames with their checksum (work_trace_fuzzer.cpp).
find_package(ZLIB REQUIRED)
edflow_add_fuzzer(fuzz_work_trace SOURCES work_trace_fuzzer.cpp LIBS edflow_retime ZLIB::ZLIB)
