# Speed of the PS's instruction-set simulator (docs/firmware_iss.md):
# build/bench/bench_iss [--json out.json] [--quick]. Like bench_platform,
# every run is a child `edflow-vp` process measured by its CPU time; the
# loop images are hand-assembled (tests/firmware/arm_image.cpp), the
# slowdown uses the shipped edflow-firmware.elf when it was built.
add_executable(bench_iss bench_iss.cpp ${CMAKE_SOURCE_DIR}/tests/firmware/arm_image.cpp)
target_link_libraries(bench_iss PRIVATE fmt::fmt nlohmann_json::nlohmann_json edflow_warnings)
target_include_directories(bench_iss PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(bench_iss PRIVATE EDFLOW_SHARED_DIR="${EDFLOW_SHARED_DIR}"
                           EDFLOW_VP_PATH="$<TARGET_FILE:edflow-vp>"
                           EDFLOW_BINARY_DIR="${CMAKE_BINARY_DIR}"
                           EDFLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(bench_iss edflow-vp)
set_target_properties(bench_iss PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
