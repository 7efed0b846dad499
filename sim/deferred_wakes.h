// Waking a blocked process only when it has a batch to do.
//
// A pipeline of FIFOs that is full in simulation order (every writer a
// FIFO's depth ahead of its reader) otherwise moves one item per process
// activation: the last reader takes one item and wakes its writer, which
// writes one item into the freed slot and blocks again, and so on up the
// chain; the same for readers of empty FIFOs in a starved pipeline. On
// demo01 that was 12 blocking waits (thread switches) per input event. So
// a FIFO wakes its blocked writer at once only when it is at most half
// full, its blocked reader only when it is at least half full (or closed);
// otherwise the wake is deferred here.
//
// Deferring only reorders processes within the kernel's schedule; every
// time the model computes comes from the FIFO formulas and horizons
// (timed_fifo.h, local_clock.h), never from that order, so the results
// are unchanged. What must not change is liveness: a deferred wake is
// issued before the kernel could run out of things to do at the current
// time (before any process yields with nothing else runnable now) and when
// a process finishes. Only one process runs at a time, and every process
// yields through LocalClock or TimedFifo (which call yielding() first), so
// one list for the whole simulation is enough.
#pragma once
#include <cstddef>
#include <vector>

#include <systemc>

#include "sim/interrupt.h"

namespace edflow::sim {

// A FIFO with a blocked side whose wake was deferred.
class DeferredWake {
 public:
  virtual ~DeferredWake() = default;
  // Wakes whichever side is still blocked.
  virtual void wake_deferred() = 0;
};

class DeferredWakes {
 public:
  // Off: every FIFO wakes its blocked side on every item, the simple path
  // (tests/sim/decoupling_test.cpp runs both and compares).
  static void set_enabled(bool on) { enabled_ref() = on; }
  static bool enabled() { return enabled_ref(); }
  static void defer(DeferredWake* w) { list().push_back(w); }
  // The running process is about to wait: issue the deferred wakes if
  // nothing else could run at the current time. Every wait passes here, so
  // this is also where a run asked to stop is stopped if it does not drain
  // (interrupt.h).
  static void yielding() {
    if (halt_pending()) [[unlikely]] halt_if_overdue();
    if (!list().empty() && !sc_core::sc_pending_activity_at_current_time()) flush();
  }
  // The running process ends (or parks for good): issue them all.
  static void flush() {
    auto& l = list();
    // A woken process only runs after this one yields, so the list does
    // not change under the loop.
    for (DeferredWake* w : l) w->wake_deferred();
    l.clear();
  }
  // A FIFO that goes away must not be woken later.
  static void forget(DeferredWake* w) {
    auto& l = list();
    for (size_t i = 0; i < l.size();)
      if (l[i] == w) l.erase(l.begin() + static_cast<std::ptrdiff_t>(i));
      else ++i;
  }

 private:
  static bool& enabled_ref() {
    static bool on = true;
    return on;
  }
  static std::vector<DeferredWake*>& list() {
    static std::vector<DeferredWake*> l;
    return l;
  }
};

}  // namespace edflow::sim
