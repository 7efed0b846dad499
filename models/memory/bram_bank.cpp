#include "models/memory/bram_bank.h"

#include <stdexcept>

namespace edflow::memory {

BramBank::BramBank(BramBankSpec spec)
    : spec_(std::move(spec)), mapping_(map_to_bram18k(spec_.depth, spec_.width, spec_.ports)) {}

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
    auto& taken = used_[c];
    const int free = able & ~taken;
    if (free) {
      taken = static_cast<uint8_t>(taken | (free & -free));  // lowest free port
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
  if (c > latest_) latest_ = c;
  forget_before(latest_);
  return c;
}

// Accesses arrive nearly in cycle order (PEs run ahead by at most a
// quantum); keep a window of cycles so the map stays small.
void BramBank::forget_before(uint64_t cycle) {
  constexpr uint64_t kWindow = 1 << 16;
  if (used_.size() < 2 * kWindow || cycle < kWindow) return;
  used_.erase(used_.begin(), used_.lower_bound(cycle - kWindow));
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
