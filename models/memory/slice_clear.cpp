#include "models/memory/slice_clear.h"

#include <algorithm>
#include <stdexcept>

namespace edflow::memory {

BackgroundClear::BackgroundClear(int64_t words_per_slice, int words_per_cycle,
                                 bool stall_early_rotation, bool spare)
    : words_per_slice_(words_per_slice),
      words_per_cycle_(words_per_cycle),
      clear_cycles_(words_per_cycle > 0 ? (words_per_slice + words_per_cycle - 1) / words_per_cycle
                                        : 0),
      stall_(stall_early_rotation),
      spare_(spare) {
  if (words_per_slice < 1 || words_per_cycle < 1)
    throw std::invalid_argument("BackgroundClear: words per slice and per cycle must be >= 1");
}

uint64_t BackgroundClear::rotate(uint64_t cycle) {
  ++counts_.rotations;
  if (!spare_) {  // the new slice t is cleared now, the event waits for it
    counts_.stall_cycles += static_cast<uint64_t>(clear_cycles_);
    counts_.words_cleared += static_cast<uint64_t>(words_per_slice_);
    started_at_ = cycle;
    done_at_ = cycle + static_cast<uint64_t>(clear_cycles_);
    return done_at_;
  }
  uint64_t at = cycle;
  if (counts_.rotations > 1) {
    if (cycle < done_at_) {
      if (stall_) {
        counts_.stall_cycles += done_at_ - cycle;
        at = done_at_;
        counts_.words_cleared += static_cast<uint64_t>(words_per_slice_);
      } else {
        ++counts_.early_rotations;
        const uint64_t done_words = (cycle - started_at_) * static_cast<uint64_t>(words_per_cycle_);
        counts_.dirty_words += static_cast<uint64_t>(words_per_slice_) - done_words;
        counts_.words_cleared += done_words;
      }
    } else {
      counts_.words_cleared += static_cast<uint64_t>(words_per_slice_);
    }
  }
  started_at_ = at;
  done_at_ = at + static_cast<uint64_t>(clear_cycles_);
  return at;
}

}  // namespace edflow::memory
