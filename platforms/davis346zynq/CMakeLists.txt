# The virtual DAVIS346Zynq camera, one folder per side of the block diagram
# (thesis Fig. 5.1): the top (the camera, its parameters, the register map),
# sensor/ (the DAVIS346 pixel array replayed or generated), pl/ (the DAVIS
# controller and the PL blocks around the EDFLOW IP: AER, multiplexer,
# playback generator, stream switch and duplicate, VGA path, USB output),
# edflow/ (the EDFLOW IP: SFAST and ABMOF), ps/ (the Zynq PS: firmware,
# console UART, AXI4-Lite master, SD card, the ISS) and host/ (the PC at the
# far end of the USB cable).
file(GLOB EDFLOW_PLATFORM_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sensor/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/pl/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/edflow/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/ps/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/host/*.cpp)
add_library(edflow_platform STATIC ${EDFLOW_PLATFORM_SOURCES})
# The VGA frames (event_stream_to_frame.cpp) are PNG files written with
# libpng (png_file.cpp), not OpenCV's imgcodecs: that one loads ~120 more
# shared libraries (GDAL, GDCM, ...) at every start of edflow-vp.
find_package(PNG REQUIRED)
# camera_params.cpp finds scenarios/variants/ there, as power/ finds its profiles.
target_compile_definitions(edflow_platform PRIVATE EDFLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(edflow_platform PUBLIC edflow_sim edflow_models edflow_io edflow_opencv edflow_retime
                      PRIVATE PNG::PNG edflow_warnings)
