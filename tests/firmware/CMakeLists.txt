edflow_add_test(firmware_console_test SOURCES console_test.cpp LIBS edflow_firmware)
edflow_add_test(firmware_ps_script_test SOURCES ps_script_test.cpp LIBS edflow_platform edflow_test_support)
edflow_add_test(firmware_platform_console_test SOURCES platform_console_test.cpp camera_run.cpp
                LIBS edflow_platform edflow_io edflow_test_support)
edflow_add_test(firmware_bridge_test SOURCES bridge_test.cpp LIBS edflow_platform edflow_test_support)
edflow_add_test(firmware_bridge_limits_test SOURCES bridge_limits_test.cpp LIBS edflow_platform edflow_test_support)
edflow_add_test(firmware_playback_test SOURCES playback_test.cpp camera_run.cpp
                LIBS edflow_platform edflow_io edflow_test_support)
edflow_add_test(firmware_usb_control_test SOURCES usb_control_test.cpp camera_run.cpp
                LIBS edflow_platform edflow_io edflow_test_support)
# The test reads the frames back with OpenCV's imgcodecs (the platform
# writes them with libpng): an independent decoder.
find_library(EDFLOW_OPENCV_IMGCODECS opencv_imgcodecs REQUIRED)
edflow_add_test(firmware_vga_test SOURCES vga_test.cpp
                LIBS edflow_platform edflow_test_support ${EDFLOW_OPENCV_IMGCODECS})
# The ARM firmware on the instruction-set simulator (docs/firmware_iss.md).
edflow_add_test(firmware_iss_errors_test SOURCES iss_errors_test.cpp arm_image.cpp camera_run.cpp
                LIBS edflow_platform edflow_io edflow_test_support)
edflow_add_test(firmware_iss_console_test SOURCES iss_console_test.cpp camera_run.cpp
                LIBS edflow_platform edflow_io edflow_test_support)
# Reset values follow their parameters, over the PS path and over EP0.
edflow_add_test(firmware_register_reset_test SOURCES register_reset_test.cpp camera_run.cpp
                LIBS edflow_platform edflow_io edflow_test_support)
# SFAST's area threshold status follows the k in use (preProcessStream).
edflow_add_test(firmware_sfast_area_threshold_test SOURCES sfast_area_threshold_test.cpp camera_run.cpp
                LIBS edflow_platform edflow_io edflow_test_support)
