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
  // Returns a token for unblock(). The names are kept by reference, not
  // copied: a FIFO blocks its reader or writer on most items, and the
  // process and the FIFO that own these strings outlive the run.
  size_t block(const std::string& process, const std::string& fifo, const char* reason,
               Tick local_time);
  void unblock(size_t token);
  std::vector<BlockedProcess> blocked() const;
  void clear() { slots_.clear(); }

 private:
  struct Slot {
    const std::string* process = nullptr;
    const std::string* fifo = nullptr;
    const char* reason = "";
    Tick local_time = 0;
    bool used = false;
  };
  std::vector<Slot> slots_;
};

}  // namespace edflow::sim
