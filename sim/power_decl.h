// What a block's counters cost in power, declared where the block is built
// (power/activity.h prices the declarations, never the block's name): the
// power module it belongs to ("abmof.rw_slices", "aer", "usb"), the ABMOF
// scale it works on, and which of its counters count which action of the
// technology profile. A block renamed or moved in the hierarchy keeps its
// power; a block whose counters cost nothing on chip says why. Plain data,
// free of the power model: actions are the profile's keys (power::action_name).
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace edflow::sim {

struct PowerUse {
  std::string counter;  // one of the group's counters, "words_read"
  std::string action;   // the profile action it counts, "bram18k_read"; or
                        // "events_in" / "flow_vectors", the run's totals
  std::string ram;      // "": one action per count; else the RAM one access
                        // enables primitives of ("abmof_slice" at the scale, "sfast_slice")
};

struct PowerDecl {
  std::string module;          // the power module; empty: not declared
  int scale = -1;              // the ABMOF scale of an abmof_slice access (-1: none)
  std::vector<PowerUse> uses;
  std::string not_priced;      // non-empty: why its counters cost no on-chip power

  bool declared() const { return !module.empty() || !not_priced.empty(); }
};

// A FIFO of `module`: its writes and reads.
inline PowerDecl fifo_power(std::string module) {
  return {std::move(module), -1, {{"pushes", "fifo_push", ""}, {"pops", "fifo_pop", ""}}, ""};
}

// A block whose counters are outside the modelled chip (the host PC, the SD card).
inline PowerDecl unpriced_power(std::string why) { return {"", -1, {}, std::move(why)}; }

}  // namespace edflow::sim
