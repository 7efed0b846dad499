// A finding: the model saw the as-built hardware misbehave (a counter
// wrapped, an array was read out of bounds, a USB packet exceeds the
// standard). Findings go into every report; they are what the tool is for.
#pragma once
#include <cstdint>
#include <functional>
#include <string>

namespace edflow {

struct Finding {
  std::string code;     // stable identifier, e.g. "abmof.valid_count_9bit_wrap"
  std::string place;    // hierarchical name of the block, e.g. "top.edflow.abmof.rw_slices"
  std::string message;  // one sentence a hardware architect understands
  int64_t t_us = -1;    // event timestamp (or simulated time in us) where it first happened
  int64_t event_index = -1;  // index of the input event, -1 if not tied to one
  uint64_t occurrences = 1;  // how often it happened in the run
};

// Receives findings as they happen. Producers report every occurrence; the
// sink keeps the first of each code and counts the rest.
using FindingSink = std::function<void(const Finding&)>;

}  // namespace edflow
