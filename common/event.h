// The DVS event as every layer of EDFLOW-VP sees it.
#pragma once
#include <cstdint>

namespace edflow {

// One polarity event. x and y are sensor pixel coordinates with the origin at
// the top left (x along the 346-pixel axis of the DAVIS346); t_us is the
// timestamp in microseconds as the file gives it (readers may rebase it);
// p is 1 for ON (brightness increase) and 0 for OFF.
struct Event {
  int64_t t_us = 0;
  uint16_t x = 0;
  uint16_t y = 0;
  uint8_t p = 0;

  friend bool operator==(const Event&, const Event&) = default;
};

}  // namespace edflow
