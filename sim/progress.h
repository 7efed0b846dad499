// Progress of a long run on stderr: events done, simulated time, rate.
// Silent when stderr is not a terminal, with --quiet, and for runs shorter
// than a couple of seconds.
#pragma once
#include <chrono>
#include <cstdint>

#include "sim/time.h"

namespace edflow::sim {

class Progress {
 public:
  // total: events expected (0 if unknown).
  Progress(bool enabled, uint64_t total = 0);
  ~Progress();
  // Cheap enough to call per event: looks at the wall clock every 4096 calls.
  void update(uint64_t events, Tick simulated) {
    if (!enabled_ || (++calls_ & 4095)) return;
    maybe_print(events, simulated);
  }
  void finish();
  static bool stderr_is_terminal();

 private:
  void maybe_print(uint64_t events, Tick simulated);
  bool enabled_;
  uint64_t total_;
  uint64_t calls_ = 0;
  bool printed_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace edflow::sim
