// preProcessStream (§6.4.2; HLS: preProcessStream in sfast.cpp): SFAST's
// own copy of the slice rotation (same rule as ABMOF's, separate counters)
// and the border rule: events whose coarse address (x >> 2, y >> 2) lies
// within border_cells of the sensor edge get timestamp 0, which the later
// stages read as "do not check". So an event at t = 0 is never a corner.
#pragma once
#include <cstdint>

#include "common/event.h"
#include "reference/finding_log.h"
#include "reference/slice_rotator.h"

namespace edflow::ref {

// What preProcessStream hands to rwSAE.
struct SfastPreProcessed {
  uint32_t x = 0, y = 0;  // addresses at the IP's address width (10 bits as built)
  uint32_t ts = 0;        // 32-bit timestamp, 0 = do not check (border or t = 0)
  uint8_t slot = 0;       // write slice
  bool rotated = false;
  bool border = false;
};

class SfastPreProcess {
 public:
  SfastPreProcess(const SliceRotatorConfig& rotation, int border_cells, int sensor_width,
                  int sensor_height);
  SfastPreProcessed process(const Event& e, int area_threshold, FindingLog* log);
  const SliceRotator& rotator() const { return rotator_; }

 private:
  SliceRotator rotator_;
  int border_cells_, coarse_w_, coarse_h_;
  uint32_t mask_;
};

}  // namespace edflow::ref
