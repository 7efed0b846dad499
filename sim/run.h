// Runs an elaborated model to completion and says how it ended: all PEs
// drained, interrupted by the user, or deadlocked (with who waits on what).
#pragma once
#include <string>
#include <vector>

#include "sim/blocking.h"
#include "sim/time.h"

namespace edflow::sim {

struct RunOutcome {
  bool deadlock = false;
  std::vector<BlockedProcess> blocked;  // set on deadlock
  Tick deadlock_time = 0;               // latest local time of a blocked process
  Tick end_time = 0;                    // latest FIFO activity
  double wall_seconds = 0.0;
  // Stopped where it was (interrupt.h): a stop was asked (stop_reason) and
  // the pipeline did not drain in time. Not a deadlock.
  bool halted = false;
  // One sentence for messages: "deadlock at 12.3 us: top.a waits on top.f (full) ..."
  std::string deadlock_message() const;
};

// sc_start() until no activity is left (or a stop that did not drain,
// interrupt.h); then checks that every PE finished. Sets the global quantum
// first (0: no temporal decoupling).
RunOutcome run_to_completion(Tick quantum);

}  // namespace edflow::sim
