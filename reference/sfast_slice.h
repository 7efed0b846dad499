// SFAST's own copy of the coarse-scale slices (HLS: glPLSFASTSliceScale2,
// writeSFASTPix / resetSFASTPix / the ring reads of rwSAEPerfectLoopStreamV2
// in sfast.cpp). 4 slices of 128 rows x 4 words, a word holding 32 pixels
// along x at 4 bits, counts saturating at 15. Stored one byte per pixel.
// Per event the hardware (rwSAE, 7 pipelined steps) writes the event's
// pixel in slice t, clears one word of slice t+3 (the next to be written;
// 1024-step counter, so the spare slice is swept twice per counter period)
// and reads the ring around the event from slice t+1.
#pragma once
#include <array>
#include <cstdint>
#include <span>

#include "reference/finding_log.h"
#include "reference/sfast_ring.h"

namespace edflow::ref {

class SfastSlice {
 public:
  static constexpr int kSlices = 4;
  static constexpr int kRows = 128;      // y >> 2 (array dim 1 as built)
  static constexpr int kWords = 4;       // 32-pixel words along x >> 2
  static constexpr int kCols = kWords * 32;

  SfastSlice();

  // writeSFASTPix: saturating +1 at (x >> 2, y >> 2) of slice slot; x, y 10-bit.
  void accumulate(uint32_t x, uint32_t y, uint8_t slot, FindingLog* log);
  // resetSFASTPix with its free-running 10-bit counter: clears one word of
  // slice slot and advances the counter.
  void clear_next_word(uint8_t slot);
  // The thesis variant: the whole slot, when it becomes slice t.
  void clear_slot(uint8_t slot) { px_[slot & 3] = {}; }
  // The ring around (x >> 2, y >> 2) in slice slot; coordinates wrap at 10
  // bits like X_TYPE/Y_TYPE, pixels outside the array read 0 (the C model
  // reads out of bounds there; only border events, whose result is unused).
  RingValues read_ring(uint32_t x, uint32_t y, uint8_t slot, std::span<const RingOffset> ring,
                       FindingLog* log) const;

  uint8_t pixel(uint8_t slot, int row, int col) const { return px_[slot][row][col]; }
  uint32_t clear_counter() const { return clear_count_; }

 private:
  std::array<std::array<std::array<uint8_t, kCols>, kRows>, kSlices> px_{};
  uint32_t clear_count_ = 0;  // ap_uint<10> resetCnt
};

}  // namespace edflow::ref
