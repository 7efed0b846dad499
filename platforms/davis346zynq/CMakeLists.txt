# The virtual DAVIS346Zynq camera.
add_library(edflow_platform STATIC
  davis346zynq.cpp dvs_state_machine.cpp host_sink.cpp multiplexer_state_machine.cpp
  run_platform.cpp sensor_replay.cpp usb_word_format.cpp)
target_link_libraries(edflow_platform PUBLIC edflow_sim edflow_models edflow_io
                      PRIVATE edflow_warnings)
