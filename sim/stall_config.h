// The parameters of stall injection (sim/stall_injection.h): plain
// Params, so the parameter tree binds them without the simulation core.
#pragma once
#include <cstdint>
#include <string>

#include "common/param.h"

namespace edflow::sim {

enum class StallMode : uint8_t { Random, Pattern };

}  // namespace edflow::sim
template <>
struct edflow::EnumNames<edflow::sim::StallMode> {
  static constexpr std::array<const char*, 2> names{"random", "pattern"};
};
namespace edflow::sim {

struct StallConfig {
  Param<std::string> pes{"", "stall.pes",
                         "PEs (glob over hierarchical names, e.g. top.edflow.abmof_s*_col_sad) that pause "
                         "after some items (injected stalls); empty: off",
                         "", ""};  // text: no range
  Param<StallMode> mode{StallMode::Random, "stall.mode",
                        "random: each item stalls with stall.probability; pattern: item n stalls when "
                        "n mod stall.every < stall.burst (n counted per PE from 0)",
                        StallMode::Random, StallMode::Pattern};
  Param<double> probability{0.5, "stall.probability", "random mode: the chance an item stalls", 0.0, 1.0,
                            Unit::fraction};
  Param<int> every{10, "stall.every", "pattern mode: the period, items", 1, 1 << 30, Unit::events};
  Param<int> burst{1, "stall.burst", "pattern mode: items stalled in a row at the start of each period", 1,
                   1 << 30, Unit::events};
  Param<int> cycles{10, "stall.cycles", "cycles of the PE's clock it pauses after a stalled item", 1, 1 << 20,
                    Unit::cycles};
  Param<int64_t> seed{1, "stall.seed",
                      "random mode: the seed (each PE draws from its own stream, from the seed and "
                      "its name: the same whatever the kernel's order)",
                      0, INT64_MAX};

  bool on() const { return !pes.get().empty(); }
  template <class F>
  void visit(F&& f) const {
    f(pes), f(mode), f(probability), f(every), f(burst), f(cycles), f(seed);
  }
};

}  // namespace edflow::sim
