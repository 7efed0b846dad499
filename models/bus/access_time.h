// The absolute simulated time of an AXI4-Lite access, carried with the
// payload (an ignorable TLM-2.0 extension). Loosely-timed initiators
// express time as kernel time + annotated delay, which cannot say "earlier
// than the kernel". An initiator that ran behind the kernel (it waited for
// another process to make progress) attaches its exact local time, and
// every hop adds its cost to it as it adds to the delay, so the register
// hooks see the same time whatever the kernel's interleaving.
//
// With `initiator`, the initiator's local clock moves with the transfer:
// at each hop its horizon becomes the transfer's time. A register hook
// that must wait for another process (a TimedRegister read) then never
// waits on a process that waits for the initiator's horizon in turn.
#pragma once
#include <tlm>

#include "sim/local_clock.h"
#include "sim/time.h"

namespace edflow::bus {

struct AccessTime : tlm::tlm_extension<AccessTime> {
  sim::Tick t = 0;
  // When the initiator started the transfer (before its own path to the
  // interconnect): the "issued" time of a register write's record.
  sim::Tick issued = 0;
  sim::LocalClock* initiator = nullptr;
  tlm::tlm_extension_base* clone() const override {
    auto* e = new AccessTime;
    e->t = t;
    e->issued = issued;
    e->initiator = initiator;
    return e;
  }
  void copy_from(const tlm::tlm_extension_base& o) override {
    t = static_cast<const AccessTime&>(o).t;
    issued = static_cast<const AccessTime&>(o).issued;
    initiator = static_cast<const AccessTime&>(o).initiator;
  }
};

// The time an access starts at the target: the extension's if present.
inline sim::Tick access_start(tlm::tlm_generic_payload& p, const sc_core::sc_time& delay) {
  if (auto* at = p.get_extension<AccessTime>()) return at->t;
  return sim::kernel_now() + delay.value();
}

// When the initiator issued the access: the extension's if present, else
// its start at the target.
inline sim::Tick access_issued(tlm::tlm_generic_payload& p, const sc_core::sc_time& delay) {
  if (auto* at = p.get_extension<AccessTime>()) return at->issued;
  return sim::kernel_now() + delay.value();
}

// Adds `cost` to the access: to the delay, and to the extension if any.
inline void add_access_cost(tlm::tlm_generic_payload& p, sc_core::sc_time& delay, sim::Tick cost) {
  delay += sim::to_sc_time(cost);
  if (auto* at = p.get_extension<AccessTime>()) {
    at->t += cost;
    if (at->initiator) at->initiator->advance_to(at->t);
  }
}

}  // namespace edflow::bus
