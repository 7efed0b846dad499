// Pictures of the flow the hardware made: one frame of events with the
// corners marked and the valid flow vectors drawn as arrows coloured by
// their direction of motion, a colour wheel as legend and, around it, the
// histogram of the frame's directions (edflow-vp render).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "common/event.h"

namespace edflow::app {

// One event with its per-event result (the golden row layout).
struct RenderedEvent {
  Event e;
  bool corner = false;
  bool valid = false;  // a flow vector was output
  int ofx = 0, ofy = 0;  // as output: from the current slice back to the older one (minus the motion)
};

class FlowFrame {
 public:
  FlowFrame(int width, int height, int scale);
  void add(const RenderedEvent& r);
  // The picture, with a caption (its time span and counts).
  cv::Mat draw(const std::string& caption) const;
  bool empty() const { return events_ == 0; }

 private:
  int width_, height_, scale_;
  std::vector<uint16_t> counts_;
  std::vector<RenderedEvent> corners_, vectors_;
  std::array<uint64_t, 16> directions_{};
  uint64_t events_ = 0;
};

// BGR colour of a direction of motion (dx, dy in image axes, y down).
cv::Scalar direction_colour(double dx, double dy);

}  // namespace edflow::app
