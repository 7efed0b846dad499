# Pictures of a run (issue 20): render's video and per-event view, read back
# with OpenCV (an independent decoder), and the HTML page in a headless
# chromium.
find_library(EDFLOW_OPENCV_IMGCODECS opencv_imgcodecs REQUIRED)
find_library(EDFLOW_OPENCV_VIDEOIO opencv_videoio REQUIRED)
edflow_add_test(pictures_render_test SOURCES render_video_test.cpp event_view_test.cpp series_power_test.cpp
                LIBS edflow_opencv ${EDFLOW_OPENCV_IMGCODECS} ${EDFLOW_OPENCV_VIDEOIO} nlohmann_json::nlohmann_json)
add_dependencies(pictures_render_test edflow-vp)
edflow_add_test(pictures_html_test SOURCES html_page_test.cpp LIBS edflow_opencv ${EDFLOW_OPENCV_IMGCODECS})
target_compile_definitions(pictures_html_test PRIVATE EDFLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(pictures_html_test edflow-vp)
