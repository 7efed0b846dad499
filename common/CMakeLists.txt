add_library(edflow_common INTERFACE)
target_include_directories(edflow_common INTERFACE ${CMAKE_SOURCE_DIR})
