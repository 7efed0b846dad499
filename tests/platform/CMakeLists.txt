edflow_add_test(platform_run_command_test SOURCES run_command_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(platform_run_command_test edflow-vp)
edflow_add_test(platform_interrupt_test SOURCES interrupt_test.cpp LIBS edflow_io nlohmann_json::nlohmann_json)
add_dependencies(platform_interrupt_test edflow-vp)
find_package(ZLIB REQUIRED)
edflow_add_test(platform_golden_test SOURCES golden_platform_test.cpp LIBS nlohmann_json::nlohmann_json ZLIB::ZLIB)
add_dependencies(platform_golden_test edflow-vp)
edflow_add_test(platform_limits_test SOURCES aer_usb_limits_test.cpp LIBS edflow_test_support)
add_dependencies(platform_limits_test edflow-vp)
edflow_add_test(platform_timing_grid_test SOURCES timing_grid_test.cpp LIBS edflow_test_support fmt::fmt)
add_dependencies(platform_timing_grid_test edflow-vp)
edflow_add_test(platform_sensor_size_test SOURCES sensor_size_test.cpp LIBS edflow_test_support edflow_io edflow_reference)
add_dependencies(platform_sensor_size_test edflow-vp)
edflow_add_test(platform_sweep_test SOURCES sweep_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(platform_sweep_test edflow-vp)
edflow_add_test(platform_slice_memory_test SOURCES slice_memory_test.cpp LIBS edflow_test_support)
add_dependencies(platform_slice_memory_test edflow-vp)
edflow_add_test(platform_efast_test SOURCES efast_platform_test.cpp
                LIBS edflow_test_support edflow_platform edflow_io nlohmann_json::nlohmann_json)
add_dependencies(platform_efast_test edflow-vp)
edflow_add_test(platform_scales_test SOURCES scales_test.cpp LIBS edflow_test_support fmt::fmt)
add_dependencies(platform_scales_test edflow-vp)
edflow_add_test(platform_fused_stages_test SOURCES fused_stages_test.cpp ../firmware/camera_run.cpp
                LIBS edflow_platform edflow_io edflow_test_support)
edflow_add_test(platform_replay_plain_path_test SOURCES replay_plain_path_test.cpp LIBS edflow_io)
edflow_add_test(platform_stream_generator_test SOURCES stream_generator_test.cpp LIBS edflow_platform)
edflow_add_test(platform_dvs_full_check_test SOURCES dvs_full_check_test.cpp ../firmware/camera_run.cpp
                LIBS edflow_platform edflow_io edflow_test_support)
edflow_add_test(platform_delivered_accuracy_test SOURCES delivered_accuracy_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(platform_delivered_accuracy_test edflow-vp)
edflow_add_test(platform_param_tree_test SOURCES param_tree_test.cpp LIBS edflow_platform)
edflow_add_test(platform_param_cli_test SOURCES param_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(platform_param_cli_test edflow-vp)
# Outputs against a binary built from main before a restructuring: every
# rows and host file byte-identical, every report identical but for the
# fields that name parameters. Give -DEDFLOW_BASE_VP=path/to/base/edflow-vp.
set(EDFLOW_BASE_VP "" CACHE FILEPATH "edflow-vp built from main, for platform_same_outputs_as_base")
if(EDFLOW_BASE_VP)
  add_test(NAME platform_same_outputs_as_base
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/same_outputs_as_base.py ${EDFLOW_BASE_VP}
                   $<TARGET_FILE:edflow-vp> ${EDFLOW_SHARED_DIR})
  set_tests_properties(platform_same_outputs_as_base PROPERTIES TIMEOUT 600)
endif()
