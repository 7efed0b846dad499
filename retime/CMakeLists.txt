# The work trace and the re-timer (issue 22): no SystemC kernel.
add_library(edflow_retime STATIC work_trace.cpp back_end_retimer.cpp chain_retimer.cpp front_end_retimer.cpp)
find_package(ZLIB REQUIRED)
target_link_libraries(edflow_retime PUBLIC edflow_sim nlohmann_json::nlohmann_json fmt::fmt PRIVATE edflow_output ZLIB::ZLIB edflow_warnings)
