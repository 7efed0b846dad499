edflow_add_test(synth_emulator_test SOURCES emulator_test.cpp LIBS edflow_synth)
edflow_add_test(synth_scene_test SOURCES scene_test.cpp LIBS edflow_synth)
target_compile_definitions(synth_scene_test PRIVATE
  EDFLOW_SCENARIOS_DIR="${CMAKE_SOURCE_DIR}/scenarios/synth")
