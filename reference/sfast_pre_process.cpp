#include "reference/sfast_pre_process.h"

namespace edflow::ref {

SfastPreProcess::SfastPreProcess(const SliceRotatorConfig& rotation, int border_cells,
                                 int sensor_width, int sensor_height)
    : rotator_(rotation, SliceGeometry::for_sensor(sensor_width, sensor_height)),
      border_cells_(border_cells),
      coarse_w_(sensor_width >> 2),
      coarse_h_(sensor_height >> 2),
      mask_(SliceGeometry::for_sensor(sensor_width, sensor_height).address_mask()) {}

SfastPreProcessed SfastPreProcess::process(const Event& e, int area_threshold, FindingLog* log) {
  rotator_.set_area_threshold(area_threshold);
  SfastPreProcessed p;
  p.rotated = rotator_.on_event(e.x, e.y, e.t_us, log);
  p.slot = rotator_.write_slot();
  p.x = e.x & mask_;
  p.y = e.y & mask_;
  int cx = e.x >> 2, cy = e.y >> 2;
  p.border = cx < border_cells_ || cx >= coarse_w_ - border_cells_ || cy < border_cells_ ||
             cy >= coarse_h_ - border_cells_;
  // Border events are marked by a zero timestamp (32 bits kept downstream).
  p.ts = p.border ? 0u : static_cast<uint32_t>(e.t_us);
  return p;
}

}  // namespace edflow::ref
