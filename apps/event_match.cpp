#include "apps/event_match.h"

#include <memory>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "io/event_stream.h"

namespace edflow::app {

namespace {

using ref::MatchPatch;

Box centred(int cx, int cy, int side) { return {cx - side / 2, cy - side / 2, cx + side / 2, cy + side / 2}; }

cv::Mat slice_image(const ref::MultiscaleSlices& m, int scale, uint8_t slot) {
  const auto& g = m.geometry();
  cv::Mat img(g.height(scale), g.width(scale), CV_8U);
  for (int row = 0; row < img.rows; ++row)
    for (int col = 0; col < img.cols; ++col) img.at<uint8_t>(row, col) = m.pixel(scale, slot, col, row);
  return img;
}

// A scale's boxes as read_patch reads them (reference/multiscale_slices.cpp):
// RB b x b around the event, SA (b + 2r) square around the event moved by
// the initial offset, the best TB at SA's centre plus the best offset.
ScaleView view_of(const EventMatch& m, const ref::AbmofAsBuilt& abmof, int s, const ref::FlowDecision& d) {
  ScaleView v;
  const auto si = static_cast<size_t>(s);
  v.present = s < abmof.scales();
  const ref::DensityCheckConfig& check = abmof.density_check();  // the limits decide() applied
  v.block = check.block[si];
  v.sad_limit = check.sad_limit[si];
  v.sensor_w = check.sensor_width >> s;
  v.sensor_h = check.sensor_height >> s;
  v.x = m.event.x >> s;
  v.y = m.event.y >> s;
  v.init = m.result.init[si];
  v.match = m.result.scale[si];
  v.inside = d.inside[si];
  v.rb = centred(v.x, v.y, v.block);
  v.sa = centred(v.x + v.init.dx, v.y + v.init.dy, v.block + 2 * MatchPatch::kRadius);
  if (v.match.found()) v.tb = centred(v.sa.cx() + v.match.dx(), v.sa.cy() + v.match.dy(), v.block);
  if (v.present) {
    v.reference = slice_image(abmof.slices(), s, static_cast<uint8_t>(m.slot + 1));
    v.target = slice_image(abmof.slices(), s, static_cast<uint8_t>(m.slot + 2));
  }
  return v;
}

}  // namespace

EventMatch match_event(const std::string& input, int64_t index, const ref::EdflowConfig& cfg) {
  auto reader = io::open_reader(input);
  auto reference = std::make_unique<ref::EdflowReference>(cfg);
  std::vector<Event> batch(8192);
  int64_t next = 0, t0 = 0;
  EventMatch m;
  m.index = index;
  while (size_t n = reader->read(batch)) {
    for (size_t i = 0; i < n && next <= index; ++i, ++next) {
      if (next == 0) t0 = batch[i].t_us;  // the golden convention (cmd_golden.cpp)
      batch[i].t_us -= t0;
      const ref::EdflowRow row = reference->process(batch[i]);
      if (next < index) continue;
      if (!row.abmof_ran)
        throw std::invalid_argument(fmt::format("--event {}: SFAST's filter mode kept it from ABMOF", index));
      m.event = batch[i];
      m.corner = row.sfast.corner;
      m.matched = row.abmof.work.matched;
      m.result = row.abmof;
    }
    if (next > index) break;
  }
  if (next <= index)
    throw std::invalid_argument(fmt::format("--event {}: {} has only {} events", index, input, next));
  // Event `index` wrote slot t and cleared words of t+3; t+1 and t+2 are as
  // the matcher read them.
  m.slot = reference->abmof().rotator().write_slot();
  const ref::FlowDecision d = reference->abmof().decide(m.event, m.result.scale, m.result.init);
  for (int s = 0; s < 3; ++s) m.scales[static_cast<size_t>(s)] = view_of(m, reference->abmof(), s, d);
  return m;
}

}  // namespace edflow::app
