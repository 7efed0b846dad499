// When something first happened in a run (a drop at its place, a FIFO
// getting full) and to which item: what an architect asks after "how many".
// Noted by the process that does it, in its own time order, so the first
// note is the earliest; one compare per note after that.
#pragma once
#include <cstdint>

#include <nlohmann/json.hpp>

#include "sim/time.h"

namespace edflow::sim {

struct FirstOccurrence {
  Tick time = kNever;
  uint64_t index = 0;  // the item's index (an event's index in the input)

  void note(Tick t, uint64_t i) {
    if (time == kNever) [[unlikely]] {
      time = t;
      index = i;
    }
  }
  bool happened() const { return time != kNever; }
  // {"t_us", "event_index"}, or null if it never happened.
  nlohmann::json to_json(const char* index_name = "event_index") const {
    if (!happened()) return nullptr;
    return {{"t_us", static_cast<double>(time) / static_cast<double>(kPsPerUs)}, {index_name, index}};
  }
};

}  // namespace edflow::sim
