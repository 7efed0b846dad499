#include "reference/sfast_slice.h"

#include <algorithm>

namespace edflow::ref {

SfastSlice::SfastSlice(SliceGeometry geometry)
    : mask_(geometry.address_mask()),
      rows_(geometry.height(2)),
      cols_(geometry.width(2)),
      px_(static_cast<size_t>(kSlices) * static_cast<size_t>(rows_) * static_cast<size_t>(cols_), 0) {}

void SfastSlice::accumulate(uint32_t x, uint32_t y, uint8_t slot, FindingLog* log) {
  uint32_t col = (x & mask_) >> 2, row = (y & mask_) >> 2;
  if (col >= static_cast<uint32_t>(cols_) || row >= static_cast<uint32_t>(rows_)) {
    note(log, Quirk::SfastWriteOutOfRange);
    return;
  }
  uint8_t& p = px_[at(slot, row, col)];
  if (p < 15) ++p;
}

void SfastSlice::clear_next_word(uint8_t slot) {
  const auto w = static_cast<uint32_t>(words());
  uint32_t row = (clear_count_ / w) % static_cast<uint32_t>(rows_);
  uint32_t word = clear_count_ % w;
  auto first = px_.begin() + static_cast<std::ptrdiff_t>(at(slot, row, word * 32));
  std::fill(first, first + 32, uint8_t{0});
  clear_count_ = (clear_count_ + 1) & mask_;
}

void SfastSlice::clear_slot(uint8_t slot) {
  auto first = px_.begin() + static_cast<std::ptrdiff_t>(at(slot, 0, 0));
  std::fill(first, first + static_cast<std::ptrdiff_t>(rows_) * cols_, uint8_t{0});
}

RingValues SfastSlice::read_ring(uint32_t x, uint32_t y, uint8_t slot,
                                 std::span<const RingOffset> ring, FindingLog* log) const {
  RingValues out;
  out.size = static_cast<uint8_t>(ring.size());
  uint32_t cx = (x & mask_) >> 2, cy = (y & mask_) >> 2;
  // One of the two circles (within kRingRadius), inside the array by that
  // radius (every event the border rule lets through): no wrap and no range
  // check, the pixels at fixed distances from the centre.
  constexpr uint32_t r = kRingRadius;
  const bool circle = ring.data() == kOuterRing.data() || ring.data() == kInnerRing.data();
  if (circle && cx >= r && cx + r < static_cast<uint32_t>(cols_) && cy >= r &&
      cy + r < static_cast<uint32_t>(rows_)) {
    const uint8_t* centre = &px_[at(slot, cy, cx)];
    for (size_t k = 0; k < ring.size(); ++k)
      out.v[k] = centre[ring[k].dy * static_cast<std::ptrdiff_t>(cols_) + ring[k].dx];
    return out;
  }
  for (size_t k = 0; k < ring.size(); ++k) {
    uint32_t col = (cx + static_cast<uint32_t>(ring[k].dx)) & mask_;
    uint32_t row = (cy + static_cast<uint32_t>(ring[k].dy)) & mask_;
    if (col >= static_cast<uint32_t>(cols_) || row >= static_cast<uint32_t>(rows_)) {
      note(log, Quirk::SfastRingReadOutOfRange);
      out.v[k] = 0;
    } else {
      out.v[k] = px_[at(slot, row, col)];
    }
  }
  return out;
}

}  // namespace edflow::ref
