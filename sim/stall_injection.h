// Stall injection (MatchLib's random-stall mode, STYLE.md 5): a PE whose
// hierarchical name matches stall.pes (an EDFLOW stage, the DAVIS
// controller's state machines, the output packer, the USB link) pauses
// stall.cycles of its clock after some of its items before it takes the
// next, as a Connections port stalled at random does; the items are chosen
// at random (stall.probability, seeded) or by a pattern (stall.burst items
// in every stall.every). The items behind wait, FIFOs fill, the latency
// grows; the function must not change (what a scenario proves with it).
// Where timing does change the function (drops, the thesis variant's
// half-full skip), the outputs differ and the report says why.
//
// Off (stall.pes empty) it costs nothing per item: a stalled PE takes the
// general path of Pe::retire (the one windows of statistics take).
#pragma once
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "sim/stall_config.h"
#include "sim/stats.h"

namespace edflow::sim {

// One PE's stalls: the cycles it pauses after each of its items, in order.
class StallInjector {
 public:
  StallInjector(const StallConfig& c, const std::string& pe, StatGroup& stats);
  uint64_t next() {
    const bool stall = random_ ? (rng_() >> 11) < threshold_ : n_ % every_ < burst_;
    ++n_;
    if (!stall) return 0;
    ++stalled_;
    cycles_ += stall_cycles_;
    return stall_cycles_;
  }

 private:
  bool random_;
  uint64_t threshold_;  // random: an item stalls when a 53-bit draw is below it (p 2^53)
  uint64_t every_, burst_, stall_cycles_;
  uint64_t n_ = 0;
  std::mt19937_64 rng_;
  Counter& stalled_;
  Counter& cycles_;
};

// Gives every PE whose name matches c.pes its injector (they live in the
// returned vector); none when off. Throws std::invalid_argument if the
// pattern matches no PE, naming a few.
std::vector<std::unique_ptr<StallInjector>> inject_stalls(const StallConfig& c);

}  // namespace edflow::sim
