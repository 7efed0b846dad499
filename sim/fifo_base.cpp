#include <algorithm>

#include "sim/timed_fifo.h"

namespace edflow::sim {

static std::vector<FifoBase*>& fifo_registry() {
  static std::vector<FifoBase*> r;
  return r;
}

FifoBase::FifoBase() { fifo_registry().push_back(this); }
FifoBase::~FifoBase() {
  auto& r = fifo_registry();
  r.erase(std::remove(r.begin(), r.end(), this), r.end());
}
const std::vector<FifoBase*>& FifoBase::all() { return fifo_registry(); }

}  // namespace edflow::sim
