# The command line: main.cpp plus one cmd_<name>.cpp per subcommand.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
# sweep/: scenarios, sweeps, their figures, results folder and Slurm arrays.
file(GLOB sweep_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sweep/*.cpp)
add_executable(edflow-vp main.cpp child_runs.cpp fifo_retimed_probes.cpp fifo_search.cpp fifo_size_saving.cpp fifo_size_table.cpp flow_render.cpp trace_options.cpp
               series_power.cpp video_output.cpp event_view.cpp event_match.cpp render_event.cpp ${command_sources} ${sweep_sources})
target_compile_definitions(edflow-vp PRIVATE EDFLOW_VP_VERSION="${PROJECT_VERSION}")
target_link_libraries(edflow-vp PRIVATE CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json edflow_warnings
                      OpenSSL::Crypto edflow_toml)
# Link every project library that exists; commands pick what they need.
foreach(lib edflow_io edflow_reference edflow_synth edflow_metrics edflow_sim edflow_models edflow_power
            edflow_platform edflow_firmware)
  if(TARGET ${lib})
    target_link_libraries(edflow-vp PRIVATE ${lib})
  endif()
endforeach()
set_target_properties(edflow-vp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# render --video: OpenCV's videoio (FFmpeg, GStreamer: ~240 shared libraries)
# in a module edflow-vp loads only then (video/video_encoder.h), beside it.
find_library(EDFLOW_OPENCV_VIDEOIO opencv_videoio REQUIRED)
add_library(edflow_video MODULE video/video_encoder.cpp)
target_link_libraries(edflow_video PRIVATE ${EDFLOW_OPENCV_VIDEOIO} edflow_opencv edflow_warnings)
set_target_properties(edflow_video PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR} PREFIX "lib")
target_link_libraries(edflow-vp PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(edflow-vp edflow_video)
