// The options of `edflow-vp render` (cmd_render.cpp) and what its two modes
// share: frames of a run's flow, and one event's match (render_event.cpp).
#pragma once
#include <cstdint>
#include <istream>
#include <string>

#include "apps/event_view.h"
#include "platforms/davis346zynq/camera_params.h"

namespace edflow::app {

struct RenderOptions {
  std::string input, rows, out, video;
  double fps = 10;
  double step_us = 0;  // 0: a frame per slice
  int scale = 2;
  size_t max_frames = 200;
  int64_t event = -1;           // --event: the index to draw, -1: frames
  davis::ParamSources params;   // --event: the reference's parameters, as the run's
};

// The --rows file, past its header (checked).
std::ifstream open_rows(const std::string& path);
// The row of event `want` at line `line`; false at the end of the file.
bool next_row(std::istream& in, const std::string& path, uint64_t line, uint64_t want, RowResult& r);

int render_event(const RenderOptions& o);

}  // namespace edflow::app
