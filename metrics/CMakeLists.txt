# metrics: flow accuracy against ground truth, slice times, the EFAST corner
# variant (its function is in reference/efast.*), and the runs through
# edflow_reference's ABMOF that feed them.
find_package(Boost REQUIRED)
add_library(edflow_metrics STATIC
  flow_accuracy.cpp
  slice_clock.cpp
  param_set.cpp
  flow_run.cpp
  flow_scoring.cpp
  delivered_flow.cpp
  imu_camera.cpp
  imu_flow.cpp
  accuracy_sources.cpp)
target_link_libraries(edflow_metrics PUBLIC edflow_common edflow_synth edflow_reference edflow_io Boost::headers
                      nlohmann_json::nlohmann_json fmt::fmt PRIVATE edflow_warnings)
