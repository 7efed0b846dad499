# metrics: flow accuracy against ground truth, slice times, the EFAST corner
# variant, and (when edflow_reference provides ABMOF) the runs that feed them.
find_package(Boost REQUIRED)
file(GLOB metrics_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(edflow_metrics STATIC ${metrics_sources})
target_link_libraries(edflow_metrics PUBLIC edflow_common edflow_synth Boost::headers
                      nlohmann_json::nlohmann_json fmt::fmt PRIVATE edflow_warnings)
