// What ABMOF did for one event (`edflow-vp render --event N`): the untimed
// as-built reference (reference/, bit-exact with the timed platform's
// rows, which the golden tests pin) replays the recording up to event N and
// keeps, per scale, the two slices the matcher read (RB from slice t-1, SA
// from slice t-2), the initial offset, the best offset and its SAD, and the
// density check's verdict: the data to see why a vector came out wrong.
#pragma once
#include <array>
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

#include "reference/edflow_reference.h"

namespace edflow::app {

// One box in a scale's pixels, corners inclusive.
struct Box {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int cx() const { return (x0 + x1) / 2; }
  int cy() const { return (y0 + y1) / 2; }
};

struct ScaleView {
  bool present = false;  // abmof.scales includes this scale
  int block = 0;         // b
  int x = 0, y = 0;      // the event in this scale's pixels
  int sensor_w = 0, sensor_h = 0;  // the sensor in this scale's pixels (the density check's border)
  ref::InitOffset init;  // where SA is centred, relative to the event
  ref::ScaleMatch match; // best offset code and its SAD (code 0x3f: none)
  int sad_limit = 0;     // a minimum SAD at or above it is rejected
  bool inside = false;   // SA inside the sensor (density check)
  Box rb, sa, tb;        // tb only when match.found()
  cv::Mat reference, target;  // the whole slices t-1 and t-2 at this scale (CV_8U counts)
};

struct EventMatch {
  int64_t index = 0;
  Event event;  // t relative to the first event, as the IPs see it
  bool corner = false, matched = false;
  uint8_t slot = 0;  // write slot t; RB from t+1 (t-1 in the thesis's terms), SA from t+2
  ref::AbmofResult result;
  std::array<ScaleView, 3> scales;
};

// Throws std::invalid_argument if the input has fewer than index + 1 events
// or SFAST's filter mode kept event `index` from ABMOF.
EventMatch match_event(const std::string& input, int64_t index, const ref::EdflowConfig& cfg);

}  // namespace edflow::app
