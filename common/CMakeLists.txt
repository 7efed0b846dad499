add_library(edflow_common INTERFACE)
target_include_directories(edflow_common INTERFACE ${CMAKE_SOURCE_DIR})
# Atomic outputs and the input/output path check every command uses.
add_library(edflow_output STATIC output_file.cpp output_guard.cpp output_path.cpp)
target_include_directories(edflow_output PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(edflow_output PRIVATE edflow_warnings)
target_link_libraries(edflow_common INTERFACE edflow_output)
