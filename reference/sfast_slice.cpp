#include "reference/sfast_slice.h"

#include <algorithm>

namespace edflow::ref {

SfastSlice::SfastSlice() = default;

void SfastSlice::accumulate(uint32_t x, uint32_t y, uint8_t slot, FindingLog* log) {
  uint32_t col = (x & 1023) >> 2, row = (y & 1023) >> 2;
  if (col >= kCols || row >= kRows) {
    note(log, Quirk::SfastWriteOutOfRange);
    return;
  }
  uint8_t& p = px_[slot][row][col];
  if (p < 15) ++p;
}

void SfastSlice::clear_next_word(uint8_t slot) {
  uint32_t row = (clear_count_ / kWords) % kRows;
  uint32_t word = clear_count_ % kWords;
  auto& r = px_[slot & 3][row];
  std::fill(r.begin() + word * 32, r.begin() + word * 32 + 32, uint8_t{0});
  clear_count_ = (clear_count_ + 1) & 1023;
}

RingValues SfastSlice::read_ring(uint32_t x, uint32_t y, uint8_t slot,
                                 std::span<const RingOffset> ring, FindingLog* log) const {
  RingValues out;
  out.size = static_cast<uint8_t>(ring.size());
  uint32_t cx = (x & 1023) >> 2, cy = (y & 1023) >> 2;
  for (size_t k = 0; k < ring.size(); ++k) {
    uint32_t col = (cx + static_cast<uint32_t>(ring[k].dx)) & 1023;
    uint32_t row = (cy + static_cast<uint32_t>(ring[k].dy)) & 1023;
    if (col >= kCols || row >= kRows) {
      note(log, Quirk::SfastRingReadOutOfRange);
      out.v[k] = 0;
    } else {
      out.v[k] = px_[slot][row][col];
    }
  }
  return out;
}

}  // namespace edflow::ref
