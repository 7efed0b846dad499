// Who is blocked on what: the data a deadlock report needs. When the kernel
// runs out of activity while processes are still blocked, the pipeline has
// deadlocked (a FIFO too shallow for a dataflow cycle, a PE that never
// drains), and this registry names the FIFOs and processes involved.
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

class BlockRegistry {
 public:
  static BlockRegistry& instance();
  // Returns a token for unblock().
  size_t block(BlockedProcess b);
  void unblock(size_t token);
  std::vector<BlockedProcess> blocked() const;
  void clear() { slots_.clear(); }

 private:
  struct Slot {
    BlockedProcess b;
    bool used = false;
  };
  std::vector<Slot> slots_;
};

}  // namespace edflow::sim
