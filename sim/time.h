// Simulated time as the timing arithmetic sees it: integer picoseconds.
//
// Every timing decision in EDFLOW-VP is computed from these ticks, never
// from sc_time_stamp(): the kernel only orders processes. That is what makes
// a run with temporal decoupling give the same statistics as one without
// (DESIGN.md, "How timing is modelled").
#pragma once
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include <systemc>

#include "sim/tick.h"

namespace edflow::sim {

inline sc_core::sc_time to_sc_time(Tick t) { return sc_core::sc_time::from_value(t); }
inline Tick kernel_now() { return sc_core::sc_time_stamp().value(); }

// A block's clock: cycles of it converted to ticks in one place (STYLE.md 4).
// Fixed once made: a PE keeps a copy of the period (sim/pe.h).
class ClockDomain {
 public:
  explicit ClockDomain(double mhz = 100.0) { set_mhz(mhz); }
  ClockDomain(const ClockDomain&) = delete;
  ClockDomain& operator=(const ClockDomain&) = delete;
  Tick period() const { return period_; }
  Tick cycles(uint64_t n) const { return n * period_; }

 private:
  void set_mhz(double mhz) {
    if (!(mhz > 0.0 && mhz <= 10'000.0))
      throw std::invalid_argument("clock frequency " + std::to_string(mhz) +
                                  " MHz is outside (0, 10000] MHz");
    period_ = static_cast<Tick>(1e6 / mhz + 0.5);
  }
  Tick period_ = 10'000;
};

}  // namespace edflow::sim
