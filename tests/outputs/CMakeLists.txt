# Outputs are atomic and never an input or another output (DESIGN.md).
edflow_add_test(outputs_file_test SOURCES output_file_test.cpp LIBS edflow_output)
edflow_add_test(outputs_command_test SOURCES output_command_test.cpp command_runner.cpp LIBS edflow_test_support)
add_dependencies(outputs_command_test edflow-vp)
edflow_add_test(outputs_cli_files_test SOURCES cli_files_test.cpp command_runner.cpp LIBS edflow_test_support)
add_dependencies(outputs_cli_files_test edflow-vp)
