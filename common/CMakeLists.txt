add_library(edflow_common INTERFACE)
target_include_directories(edflow_common INTERFACE ${CMAKE_SOURCE_DIR})
# Atomic outputs and the input/output path check every command uses.
add_library(edflow_output STATIC output_file.cpp output_guard.cpp output_path.cpp)
target_include_directories(edflow_output PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(edflow_output PRIVATE edflow_warnings)
# The findings registry (finding_registry.h): every finding code, once.
find_package(fmt REQUIRED)
add_library(edflow_findings STATIC finding_registry.cpp)
target_include_directories(edflow_findings PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(edflow_findings PUBLIC fmt::fmt PRIVATE edflow_warnings)
target_link_libraries(edflow_common INTERFACE edflow_output edflow_findings)

# The one strict TOML reader (strict_toml.h) of every file the tool reads.
find_package(tomlplusplus REQUIRED)
add_library(edflow_toml STATIC strict_toml.cpp)
target_include_directories(edflow_toml PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(edflow_toml PUBLIC tomlplusplus::tomlplusplus PRIVATE fmt::fmt edflow_warnings)

# The parameter registry (param_tree.h): every command's one parser and
# TOML reader/writer of the parameter tree. No SystemC.
add_library(edflow_param STATIC param_tree.cpp)
target_link_libraries(edflow_param PUBLIC edflow_common nlohmann_json::nlohmann_json
                      PRIVATE edflow_toml edflow_warnings)
