# Benchmarks (Google Benchmark). Build with the project; run one with
# build/bench/<name>, or all with `cmake --build build --target bench`.
add_custom_target(bench)

# edflow_add_bench(NAME SOURCES... LIBS ...)
function(edflow_add_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark edflow_warnings)
  target_compile_definitions(${name} PRIVATE EDFLOW_SHARED_DIR="${EDFLOW_SHARED_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
  add_custom_target(run_${name} COMMAND ${name} DEPENDS ${name})
  add_dependencies(bench run_${name})
endfunction()

file(GLOB children LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(child ${children})
  if(IS_DIRECTORY ${child} AND EXISTS ${child}/CMakeLists.txt)
    add_subdirectory(${child})
  endif()
endforeach()
