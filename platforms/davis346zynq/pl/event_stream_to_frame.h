// EventStreamToConstantCntFrameStream (thesis §5.3.4, Fig. 5.5): the HLS
// IP at the head of the DAVIS346Zynq's VGA path, which accumulates the
// events of a constant duration (default 10 ms, a register setting) into a
// frame, in one of three display modes: event slice (the event count is the
// pixel value; the default), TI (the most recent timestamp is the pixel
// value) or customised (here the EDFLOW flow result: direction as hue,
// length as brightness). Frames go to PNG files (frame_000000.png, ...)
// instead of the VDMA, video timing controller and VGA DAC, which are not
// modelled. Plain C++ over OpenCV, no SystemC.
//
// Pixel values (the thesis gives none): event slice 0x14 per event, as the
// public firmware's configuration "basic pixel value is 0x14", saturating
// at 255; TI 255 at the frame's end, scaled down to 1 at its start.
#pragma once
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

#include "common/event.h"

namespace edflow::davis {

enum class VgaFrameMode { Slice, Timestamp, Flow };
VgaFrameMode parse_vga_frame_mode(const std::string& s);  // slice|ts|flow, throws naming the value
const char* to_string(VgaFrameMode m);

class EventStreamToConstantCntFrameStream {
 public:
  // Throws std::invalid_argument if dir cannot be created or written.
  EventStreamToConstantCntFrameStream(std::string dir, int width, int height, int64_t frame_us,
                                      VgaFrameMode mode);
  // An event in timestamp order; flow: the EDFLOW result (valid, ofx, ofy).
  void add(const Event& e, bool flow_valid, int ofx, int ofy);
  // Writes the last frame.
  void finish();
  uint64_t frames() const { return frames_; }
  uint64_t events() const { return events_; }

 private:
  void write_frame();
  std::string dir_;
  int width_, height_;
  int64_t frame_us_;
  VgaFrameMode mode_;
  cv::Mat frame_;          // CV_8UC1, or CV_8UC3 (HSV) in flow mode
  int64_t frame_start_ = 0;
  bool started_ = false;
  uint64_t frames_ = 0, events_ = 0;
};

}  // namespace edflow::davis
