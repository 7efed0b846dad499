include(GoogleTest)

# edflow_add_test(NAME SOURCES... LIBS ...): one executable per model or
# fixture (SystemC allows one elaboration per process, STYLE.md 13).
function(edflow_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main edflow_warnings)
  target_compile_definitions(${name} PRIVATE
    EDFLOW_SHARED_DIR="${EDFLOW_SHARED_DIR}"
    EDFLOW_BINARY_DIR="${CMAKE_BINARY_DIR}")
  # Labelled by folder and by executable: `ctest -L platform`, `ctest -L '^io_test_csv$'`.
  get_filename_component(folder ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS "${folder};${name}")
endfunction()

file(GLOB children LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(child ${children})
  if(IS_DIRECTORY ${child} AND EXISTS ${child}/CMakeLists.txt)
    add_subdirectory(${child})
  endif()
endforeach()
