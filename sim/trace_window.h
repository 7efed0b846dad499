// What a trace file records: a window of simulated time, a bound on its
// size, and (VCD) which signals by hierarchical name pattern.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "sim/time.h"

namespace edflow::sim {

struct TraceOptions {
  std::string timeline;  // --timeline FILE: Chrome / Perfetto trace-event JSON
  std::string vcd;       // --vcd FILE: value change dump (GTKWave)
  std::string dot;       // --dot FILE: the PE/FIFO graph (written from the report)
  std::string series;    // --series FILE: per-window series, CSV (and the report's "series")
  Tick series_window = 1000 * kPsPerUs;
  Tick from = 0;         // window [from, to) of simulated time
  Tick to = kNever;
  uint64_t max_records = 2'000'000;   // slices, counter values, instants or value changes per file
  std::vector<std::string> signals;   // VCD: glob patterns over hierarchical names (empty: all)
  bool any() const { return !timeline.empty() || !vcd.empty() || !series.empty(); }
  bool in_window(Tick t) const { return t >= from && t < to; }
};

// Glob match ('*' any run, '?' one character) of a hierarchical name.
bool name_matches(const std::string& pattern, const std::string& name);

}  // namespace edflow::sim
