// The timing rules of a timed PE (sim/pe.h), without the kernel: an item
// accepted at a, written out L after it (later by what back-pressure held
// it), the next accepted II after it plus every stall it suffered. The
// SystemC PE base and the re-timer (retime/) apply these same functions.
#pragma once
#include "sim/tick.h"

namespace edflow::sim::pe_rules {

// The time an output wants to be written: latency after the accept, plus
// the stalls of the item's earlier outputs.
inline Tick emit_want(Tick accepted, Tick stall, Tick latency) { return accepted + stall + latency; }
// When the next item may enter.
inline Tick next_ready(Tick accepted, Tick ii, Tick stall) { return accepted + ii + stall; }
// The starved time of an item readable at t for a PE ready at `ready`.
inline Tick starved(Tick t, Tick ready) { return t > ready ? t - ready : 0; }

}  // namespace edflow::sim::pe_rules
