add_library(edflow_test_support STATIC isolated.cpp run_tool.cpp spawn_tool.cpp)
target_link_libraries(edflow_test_support PUBLIC nlohmann_json::nlohmann_json GTest::gtest PRIVATE edflow_warnings)
target_compile_definitions(edflow_test_support PRIVATE EDFLOW_BINARY_DIR="${CMAKE_BINARY_DIR}")
