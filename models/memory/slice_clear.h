// Clearing the spare slice in the thesis variant.
//
// BackgroundClear, the thesis variant (§6.4.1): at each rotation the oldest
// slice becomes the spare and a dedicated state machine clears it through
// both ports while the others work, clear_cycles() cycles (4096 for the
// as-built layout; the thesis says "about 4086"). A rotation that comes
// before the clear has finished is counted, with the words still dirty;
// with stall_early_rotation the rotation waits instead, and the wait is
// counted (what hardware must do to stay correct).
//
// Without a spare (memory.slices = 3, the jAER software's way, §6.4.1)
// the slice that becomes t is the oldest one, cleared at the rotation:
// the rotating event waits the whole clear, every time (the "41 us" the
// thesis added the spare slice to avoid).
//
// As built, rwSlices clears a few words of the spare slice with every
// event instead (models/memory/multiscale_slice_memory.h).
#pragma once
#include <cstdint>

namespace edflow::memory {

struct ClearCounts {
  uint64_t rotations = 0;
  uint64_t early_rotations = 0;   // rotation before the spare slice was clean
  uint64_t dirty_words = 0;       // words still uncleared at those rotations
  uint64_t stall_cycles = 0;      // BackgroundClear with stalling: cycles waited
  uint64_t words_cleared = 0;
};

class BackgroundClear {
 public:
  // words_per_slice of the slowest RAM; words_per_cycle = write ports (2 at
  // true dual port); spare = false: 3 slices, the clear at each rotation.
  BackgroundClear(int64_t words_per_slice, int words_per_cycle, bool stall_early_rotation,
                  bool spare = true);
  bool spare() const { return spare_; }
  int64_t clear_cycles() const { return clear_cycles_; }
  // A rotation wanted at `cycle`; returns the cycle it happens (later only
  // when stalling). The clear of the new spare starts then.
  uint64_t rotate(uint64_t cycle);
  // Cycle the current clear finishes.
  uint64_t clear_done_at() const { return done_at_; }
  const ClearCounts& counts() const { return counts_; }

 private:
  int64_t words_per_slice_;
  int words_per_cycle_;
  int64_t clear_cycles_;
  bool stall_;
  bool spare_;
  uint64_t started_at_ = 0;
  uint64_t done_at_ = 0;  // the first slice starts clean
  ClearCounts counts_;
};

}  // namespace edflow::memory
