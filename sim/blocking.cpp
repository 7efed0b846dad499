#include "sim/blocking.h"

#include "sim/timed_fifo.h"

namespace edflow::sim {

std::vector<BlockedProcess> blocked_processes() {
  std::vector<BlockedProcess> out;
  for (const FifoBase* f : FifoBase::all()) f->add_blocked(out);
  return out;
}

}  // namespace edflow::sim
