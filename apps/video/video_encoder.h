// The interface between edflow-vp and its video module (libedflow_video.so,
// apps/video/video_encoder.cpp). OpenCV's videoio links some 240 shared
// libraries (FFmpeg, GStreamer, ...); loading them in every edflow-vp run
// would cost each run what imgcodecs did (platforms/davis346zynq/pl/png_file.h),
// so edflow-vp loads the module only when `render --video` asks for a video.
#pragma once
#include <string>

#include <opencv2/core.hpp>

namespace edflow::app {

class VideoEncoder {
 public:
  virtual ~VideoEncoder() = default;
  // Appends one BGR frame of the size given to open (checked by the caller).
  virtual void write(const cv::Mat& bgr) = 0;
  // Finishes the container; false if the file does not hold every frame.
  virtual bool close() = 0;
};

// What the module exports (extern "C", so dlsym finds it by this name):
// an encoder writing `path` with the container its extension names, or
// null with *error set.
using OpenVideoEncoder = VideoEncoder* (*)(const std::string& path, double fps, int width, int height,
                                           std::string* error);
inline constexpr const char* kOpenVideoEncoderSymbol = "edflow_open_video_encoder";

}  // namespace edflow::app
