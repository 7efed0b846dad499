# Activity-based power and resource estimates (issue 7).
file(GLOB power_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(edflow_power STATIC ${power_sources})
target_link_libraries(edflow_power PUBLIC edflow_models nlohmann_json::nlohmann_json fmt::fmt
                      PRIVATE edflow_toml edflow_warnings)
target_compile_definitions(edflow_power PRIVATE EDFLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
