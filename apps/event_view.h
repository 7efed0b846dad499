// The picture of one event's block matching (`edflow-vp render --event N`):
// per scale, coarse to fine as the hardware runs them, slice t-1 around the
// event with the reference block RB (green), and slice t-2, the slice the
// block was matched against, with the search area SA (yellow), the best
// target block TB (red) and RB's place (thin green); beside them the
// initial offset, best offset, minimum SAD against its limit and the
// density check; on top the resulting vector, and the run's row for the
// event when given. The boxes' places in the picture are returned too
// (the sidecar JSON), so a test can look for them.
#pragma once
#include <optional>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "apps/event_match.h"

namespace edflow::app {

// The run's result columns for the event (i,sfast_corner,abmof_word,rotation,valid,ofx,ofy).
struct RowResult {
  bool corner = false, rotation = false, valid = false;
  int word = 0, ofx = 0, ofy = 0;
};

struct EventView {
  cv::Mat image;
  nlohmann::json boxes;  // what was drawn where (scale pixels and picture pixels)
};

inline const cv::Scalar kRbColour{0, 255, 0}, kSaColour{0, 255, 255}, kTbColour{0, 0, 255};

EventView draw_event(const EventMatch& m, const std::optional<RowResult>& row, const std::string& input_name);

}  // namespace edflow::app
