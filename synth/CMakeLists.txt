# synth: DVS emulator and OpenCV-rendered scenes with exact ground-truth flow.
# Debian ships OpenCV's libraries without its CMake package unless the full
# libopencv-dev is installed, so the three modules are found by hand.
if(NOT TARGET edflow_opencv)
  find_path(EDFLOW_OPENCV_INCLUDE opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
  find_library(EDFLOW_OPENCV_CORE opencv_core REQUIRED)
  find_library(EDFLOW_OPENCV_IMGPROC opencv_imgproc REQUIRED)
  add_library(edflow_opencv INTERFACE)
  target_include_directories(edflow_opencv SYSTEM INTERFACE ${EDFLOW_OPENCV_INCLUDE})
  target_link_libraries(edflow_opencv INTERFACE ${EDFLOW_OPENCV_IMGPROC} ${EDFLOW_OPENCV_CORE})
endif()
add_library(edflow_synth STATIC
  texture_scene.cpp
  rotating_scene.cpp
  shapes_scene.cpp
  camera_rotation_scene.cpp
  scene_spec.cpp
  dvs_emulator.cpp
  ground_truth.cpp)
target_link_libraries(edflow_synth PUBLIC edflow_common edflow_opencv edflow_toml
                      fmt::fmt PRIVATE edflow_warnings)
