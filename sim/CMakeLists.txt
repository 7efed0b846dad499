# The simulation core: time-stamped FIFOs, PE base, statistics, reports.
add_library(edflow_sim STATIC
  blocking.cpp fifo_base.cpp interrupt.cpp pe.cpp progress.cpp kind_histogram.cpp report.cpp report_service.cpp run.cpp stats.cpp
  stall_injection.cpp trace_dot.cpp trace_hub.cpp trace_series.cpp trace_session.cpp trace_timeline.cpp trace_vcd.cpp)
target_link_libraries(edflow_sim PUBLIC edflow_systemc edflow_common edflow_param fmt::fmt
                      nlohmann_json::nlohmann_json PRIVATE OpenSSL::Crypto tomlplusplus::tomlplusplus edflow_warnings)

# Linked into every executable that uses SystemC (see the file for why).
target_sources(edflow_sim INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/sc_main_unused.cpp)
