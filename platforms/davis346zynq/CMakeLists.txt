# The virtual DAVIS346Zynq camera.
# The PS side (register map, register files, PS model, UART, bridge): ps_*.cpp, *register*.cpp.
file(GLOB EDFLOW_PS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ps_*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*register*.cpp)
add_library(edflow_platform STATIC
  davis346zynq.cpp dvs_state_machine.cpp edflow_ip.cpp host_sink.cpp multiplexer_state_machine.cpp
  multiplexer_switch.cpp event_stream_to_frame.cpp events_generator.cpp output_packer.cpp sd_card.cpp
  stream_generator.cpp
  png_file.cpp usb_control_endpoint.cpp usb_control_script.cpp vga_output.cpp
  camera_params.cpp run_platform.cpp sensor_replay.cpp usb_word_format.cpp work_recording.cpp
  ${EDFLOW_PS_SOURCES})
# The VGA frames (event_stream_to_frame.cpp) are PNG files written with
# libpng (png_file.cpp), not OpenCV's imgcodecs: that one loads ~120 more
# shared libraries (GDAL, GDCM, ...) at every start of edflow-vp.
find_package(PNG REQUIRED)
# camera_params.cpp finds scenarios/variants/ there, as power/ finds its profiles.
target_compile_definitions(edflow_platform PRIVATE EDFLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(edflow_platform PUBLIC edflow_sim edflow_models edflow_io edflow_opencv edflow_retime
                      PRIVATE PNG::PNG edflow_warnings)
