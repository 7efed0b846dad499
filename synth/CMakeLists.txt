# synth: DVS emulator and OpenCV-rendered scenes with exact ground-truth flow.
# Debian ships OpenCV's libraries without its CMake package unless the full
# libopencv-dev is installed, so the three modules are found by hand.
# They are linked statically (the -dev packages ship the .a): as shared
# libraries, imgproc's constructors (its interpolation tables) and both
# libraries' relocations cost every start of edflow-vp ~5 ms, also for the
# commands that render nothing; statically only the objects used come in.
# libopencv_core.a needs what Debian's libopencv_core.so links: TBB and
# zlib (dependencies of libopencv-core-dev), LAPACK, BLAS and GLX (runtime
# libraries OpenCV's packages install, named by soname so that no further
# -dev package is needed).
if(NOT TARGET edflow_opencv)
  find_path(EDFLOW_OPENCV_INCLUDE opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
  find_library(EDFLOW_OPENCV_CORE_A libopencv_core.a REQUIRED)
  find_library(EDFLOW_OPENCV_IMGPROC_A libopencv_imgproc.a REQUIRED)
  find_library(EDFLOW_TBB tbb REQUIRED)
  find_library(EDFLOW_LAPACK liblapack.so.3 REQUIRED)
  find_library(EDFLOW_BLAS libblas.so.3 REQUIRED)
  find_library(EDFLOW_GLX libGLX.so.0 REQUIRED)
  find_package(ZLIB REQUIRED)
  add_library(edflow_opencv INTERFACE)
  target_include_directories(edflow_opencv SYSTEM INTERFACE ${EDFLOW_OPENCV_INCLUDE})
  target_link_libraries(edflow_opencv INTERFACE ${EDFLOW_OPENCV_IMGPROC_A} ${EDFLOW_OPENCV_CORE_A} ${EDFLOW_TBB}
                        ${EDFLOW_LAPACK} ${EDFLOW_BLAS} ${EDFLOW_GLX} ZLIB::ZLIB ${CMAKE_DL_LIBS} Threads::Threads)
endif()
find_package(tomlplusplus REQUIRED)

add_library(edflow_synth STATIC
  strict_toml.cpp
  texture_scene.cpp
  rotating_scene.cpp
  shapes_scene.cpp
  scene_spec.cpp
  dvs_emulator.cpp
  ground_truth.cpp)
target_link_libraries(edflow_synth PUBLIC edflow_common edflow_opencv tomlplusplus::tomlplusplus
                      fmt::fmt PRIVATE edflow_warnings)
