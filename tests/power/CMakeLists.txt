edflow_add_test(test_power SOURCES test_profile.cpp test_resources.cpp test_estimator.cpp
                LIBS edflow_power)
target_compile_definitions(test_power PRIVATE EDFLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
