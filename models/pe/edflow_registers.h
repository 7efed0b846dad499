// The AXI4-Lite registers of the SFAST and ABMOF IPs as the timed PEs see
// them, made from the IP's register description (bus::BlockSpec: names,
// reset values; platforms/davis346zynq/edflow/*_register_desc.*).
// Configuration registers are written by the firmware and read by the PEs
// at the event they apply to; status values are written by the PEs when
// they change and read by the firmware. Both are TimedRegisters, so a
// write at simulated time t takes effect exactly from t on, whatever the
// kernel's interleaving. The register files that decode AXI4-Lite
// addresses onto these bind them by name (each()).
#pragma once
#include <cstdint>

#include "models/bus/register_spec.h"
#include "sim/timed_register.h"

namespace edflow::pe {

// A TimedRegister named after its place in the description ("sfast.config"),
// starting at the description's reset value; std::logic_error if the
// description has no such register or status value.
template <class T>
sim::TimedRegister<T> described(const bus::BlockSpec& b, const char* value) {
  return sim::TimedRegister<T>(b.path(value), static_cast<T>(b.reset_of(value)));
}

struct SfastRegisters {
  explicit SfastRegisters(const bus::BlockSpec& b)
      : spec(b),
        config(described<uint32_t>(b, "config")),
        events_in(described<uint64_t>(b, "events_in")),
        events_out(described<uint64_t>(b, "events_out")),
        corners(described<uint64_t>(b, "corners")),
        threshold(described<uint32_t>(b, "threshold")),
        area_threshold(described<uint32_t>(b, "area_threshold")) {}
  const bus::BlockSpec& spec;  // outlives this (the IP holds it)
  sim::TimedRegister<uint32_t> config;
  sim::TimedRegister<uint64_t> events_in;
  sim::TimedRegister<uint64_t> events_out;  // as built 2 per event
  sim::TimedRegister<uint64_t> corners;
  sim::TimedRegister<uint32_t> threshold;
  sim::TimedRegister<uint32_t> area_threshold;

  template <class F>
  void each(F&& f) {
    f(config), f(events_in), f(events_out), f(corners), f(threshold), f(area_threshold);
  }
};

struct AbmofRegisters {
  explicit AbmofRegisters(const bus::BlockSpec& b)
      : spec(b),
        config(described<uint32_t>(b, "config")),
        delta_ts(described<uint32_t>(b, "delta_ts")),
        area_threshold(described<uint32_t>(b, "area_threshold")),
        feedback_threshold(described<uint32_t>(b, "feedback_threshold")),
        vector_count(described<uint32_t>(b, "vector_count")),
        radius_sum(described<uint32_t>(b, "radius_sum")),
        average_target(described<uint32_t>(b, "average_target")) {}
  const bus::BlockSpec& spec;
  sim::TimedRegister<uint32_t> config;
  sim::TimedRegister<uint32_t> delta_ts;
  sim::TimedRegister<uint32_t> area_threshold;
  sim::TimedRegister<uint32_t> feedback_threshold;
  sim::TimedRegister<uint32_t> vector_count;
  sim::TimedRegister<uint32_t> radius_sum;
  sim::TimedRegister<uint32_t> average_target;

  template <class F>
  void each(F&& f) {
    f(config), f(delta_ts), f(area_threshold), f(feedback_threshold), f(vector_count),
        f(radius_sum), f(average_target);
  }
};

}  // namespace edflow::pe
