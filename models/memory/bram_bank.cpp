#include "models/memory/bram_bank.h"

#include <stdexcept>

namespace edflow::memory {

BramBank::BramBank(BramBankSpec spec)
    : spec_(std::move(spec)),
      mapping_(map_to_bram18k(spec_.depth, spec_.width, spec_.ports)),
      used_(kBlocks) {}

int BramBank::port_mask(Access kind) const {
  switch (spec_.ports) {
    case PortMode::Single: return 0b01;
    case PortMode::SimpleDual: return kind == Access::Read ? 0b10 : 0b01;
    case PortMode::TrueDual: return 0b11;
  }
  return 0b01;
}

uint64_t BramBank::access(uint64_t cycle, Access kind, int64_t address) {
  if (address < 0 || address >= spec_.depth)
    throw std::out_of_range("BRAM " + spec_.name + ": address " + std::to_string(address) +
                            " outside depth " + std::to_string(spec_.depth));
  const int able = port_mask(kind);
  uint64_t c = cycle;
  for (;;) {
    // The held write ports (the clear state machine) are busy until the
    // hold ends: an access able to use only those waits for the end; a read
    // at simple dual port still has its read port.
    const int blocked = held_at(c) ? write_mask() : 0;
    if ((able & ~blocked) == 0) {
      c = hold_until_;
      continue;
    }
    Block& b = used_[(c >> kBlockBits) % kBlocks];
    if (b.tag != c >> kBlockBits) b = {c >> kBlockBits, {0, 0}};
    const uint64_t bit = uint64_t{1} << (c & ((uint64_t{1} << kBlockBits) - 1));
    const int taken = ((b.taken[0] & bit) ? 0b01 : 0) | ((b.taken[1] & bit) ? 0b10 : 0);
    const int free = able & ~(taken | blocked);
    if (free) {
      b.taken[(free & 1) ? 0 : 1] |= bit;  // the lowest free port
      break;
    }
    ++c;
  }
  if (c != cycle) {
    ++counts_.conflicts;
    counts_.wait_cycles += c - cycle;
  }
  switch (kind) {
    case Access::Read: ++counts_.reads; break;
    case Access::Write: ++counts_.writes; break;
    case Access::Clear: ++counts_.clears; break;
  }
  return c;
}

void BramBank::hold(uint64_t from, uint64_t until, int words_per_cycle) {
  if (hold_until_ > hold_from_)
    throw std::logic_error("BRAM " + spec_.name + ": a hold begins before the last one was released");
  hold_from_ = from;
  hold_until_ = until;
  hold_words_per_cycle_ = words_per_cycle;
}

uint64_t BramBank::release(uint64_t at) {
  const uint64_t end = at < hold_until_ ? at : hold_until_;
  const uint64_t words =
      end > hold_from_ ? (end - hold_from_) * static_cast<uint64_t>(hold_words_per_cycle_) : 0;
  counts_.clears += words;
  hold_from_ = hold_until_ = 0;
  return words;
}

uint64_t BramBank::primitive_accesses(Access kind) const {
  const uint64_t per = static_cast<uint64_t>(mapping_.primitives_per_access());
  switch (kind) {
    case Access::Read: return counts_.reads * per;
    case Access::Write: return counts_.writes * per;
    case Access::Clear: return counts_.clears * per;
  }
  return 0;
}

}  // namespace edflow::memory
