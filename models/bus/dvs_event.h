// The event as it travels through the virtual camera: the recorded event,
// its index in the input, and when it left the sensor (for end-to-end
// latency).
#pragma once
#include <cstdint>

#include "common/event.h"
#include "sim/time.h"

namespace edflow::bus {

struct DvsEvent {
  Event ev;
  uint64_t index = 0;       // position in the input stream
  sim::Tick sensor_time = 0;  // when the sensor raised its request
};

}  // namespace edflow::bus
