// Who is blocked on what: the data a deadlock report needs. When the kernel
// runs out of activity while processes are still blocked, the pipeline has
// deadlocked (a FIFO too shallow for a dataflow cycle, a PE that never
// drains), and this names the FIFOs and processes involved.
#pragma once
#include <string>
#include <vector>

#include "sim/time.h"

namespace edflow::sim {

struct BlockedProcess {
  std::string process;  // the clock owner (PE path)
  std::string fifo;     // the FIFO it waits on
  std::string reason;   // "full" or "empty"
  Tick local_time = 0;  // its local time when it blocked
};

// The processes blocked on a FIFO now, FIFO by FIFO. A FIFO blocks its
// reader or writer on most items, so blocking only sets a flag and a time
// in the FIFO; the list is built from them when a deadlock is reported.
std::vector<BlockedProcess> blocked_processes();

}  // namespace edflow::sim
