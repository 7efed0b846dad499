#include "platforms/davis346zynq/pl/event_stream_to_frame.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "platforms/davis346zynq/pl/png_file.h"

namespace edflow::davis {

VgaFrameMode parse_vga_frame_mode(const std::string& s) {
  if (s == "slice") return VgaFrameMode::Slice;
  if (s == "ts") return VgaFrameMode::Timestamp;
  if (s == "flow") return VgaFrameMode::Flow;
  throw std::invalid_argument("VGA display mode '" + s + "' is not slice, ts or flow");
}

const char* to_string(VgaFrameMode m) {
  return m == VgaFrameMode::Slice ? "slice" : m == VgaFrameMode::Timestamp ? "ts" : "flow";
}

EventStreamToConstantCntFrameStream::EventStreamToConstantCntFrameStream(std::string dir, int width,
                                                                         int height, int64_t frame_us,
                                                                         VgaFrameMode mode)
    : dir_(std::move(dir)), width_(width), height_(height), frame_us_(frame_us), mode_(mode) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec || !std::filesystem::is_directory(dir_))
    throw std::invalid_argument("--vga-frames: cannot create the directory " + dir_);
  if (width_ <= 0 || height_ <= 0 || frame_us_ <= 0)
    throw std::invalid_argument("VGA frames need a sensor size and a frame duration above 0");
  frame_ = cv::Mat::zeros(height_, width_, mode_ == VgaFrameMode::Flow ? CV_8UC3 : CV_8UC1);
}

void EventStreamToConstantCntFrameStream::write_frame() {
  cv::Mat out = frame_;
  if (mode_ == VgaFrameMode::Flow) cv::cvtColor(frame_, out, cv::COLOR_HSV2BGR);
  const std::string path = fmt::format("{}/frame_{:06d}.png", dir_, frames_);
  if (!write_png(path, out)) throw std::runtime_error("cannot write the VGA frame " + path);
  ++frames_;
  frame_.setTo(cv::Scalar::all(0));
}

void EventStreamToConstantCntFrameStream::add(const Event& e, bool flow_valid, int ofx, int ofy) {
  if (!started_) {
    started_ = true;
    frame_start_ = e.t_us - e.t_us % frame_us_;
  }
  // Constant-duration frames: every period gives one, empty or not.
  while (e.t_us >= frame_start_ + frame_us_) {
    write_frame();
    frame_start_ += frame_us_;
  }
  ++events_;
  if (e.x >= width_ || e.y >= height_) return;
  switch (mode_) {
    case VgaFrameMode::Slice: {
      auto& p = frame_.at<uint8_t>(e.y, e.x);
      p = static_cast<uint8_t>(std::min(255, p + 0x14));
      break;
    }
    case VgaFrameMode::Timestamp:
      frame_.at<uint8_t>(e.y, e.x) =
          static_cast<uint8_t>(1 + (254 * (e.t_us - frame_start_)) / std::max<int64_t>(1, frame_us_ - 1));
      break;
    case VgaFrameMode::Flow:
      if (flow_valid && (ofx || ofy)) {
        const double angle = std::atan2(static_cast<double>(ofy), static_cast<double>(ofx));
        const double len = std::min(1.0, std::hypot(ofx, ofy) / 21.0);  // at most 21 px (DESIGN.md)
        // OpenCV 8-bit hue is 0..179.
        const auto hue = static_cast<uint8_t>(std::lround((angle + M_PI) / (2 * M_PI) * 179.0));
        frame_.at<cv::Vec3b>(e.y, e.x) = cv::Vec3b(hue, 255, static_cast<uint8_t>(64 + 191 * len));
      }
      break;
  }
}

void EventStreamToConstantCntFrameStream::finish() {
  if (started_) write_frame();
}

}  // namespace edflow::davis
