// Told of every change of a FIFO's fill level, in time order, as its
// occupancy accounting applies them (traces and per-window series).
#pragma once
#include <cstddef>

#include "sim/tick.h"

namespace edflow::sim {

class FifoBase;

class LevelObserver {
 public:
  virtual ~LevelObserver() = default;
  virtual void level(const FifoBase& f, Tick t, size_t level) = 0;
};

}  // namespace edflow::sim
