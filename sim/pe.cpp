#include "sim/pe.h"

#include <algorithm>

namespace edflow::sim {

static std::vector<Pe*>& registry() {
  static std::vector<Pe*> r;
  return r;
}

const std::vector<Pe*>& Pe::all() { return registry(); }

Pe::Pe(const sc_core::sc_module_name& name, const ClockDomain& clk)
    : sc_module(name),
      clk_(clk),
      stats_(this->name(), &accept_),  // a PE's actions happen at its item's accept time
      period_(clk.period()),
      windowed_(StatRegistry::instance().windows_on()),
      ii_(stats_.distribution("ii", "cycles", "time between accepted items",
                              static_cast<double>(clk.period()))),
      latency_(stats_.distribution("latency", "cycles", "accept to result written",
                                   static_cast<double>(clk.period()))),
      items_in_(stats_.counter("items_in", "items", "items accepted")),
      items_out_(stats_.counter("items_out", "items", "results written")),
      busy_(stats_.counter("busy_time", "ps", "time the initiation slot was occupied (sum of II)")),
      starved_(stats_.counter("starved_time", "ps", "time waiting for input (input FIFO empty)")),
      backpressure_(stats_.counter("backpressure_time", "ps",
                                   "time stalled by a full output FIFO")),
      clock_(this->name()) {
  registry().push_back(this);
}

Pe::~Pe() {
  auto& r = registry();
  r.erase(std::remove(r.begin(), r.end(), this), r.end());
}

}  // namespace edflow::sim
