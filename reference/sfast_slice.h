// SFAST's own copy of the coarse-scale slices (HLS: glPLSFASTSliceScale2,
// writeSFASTPix / resetSFASTPix / the ring reads of rwSAEPerfectLoopStreamV2
// in sfast.cpp). 4 slices of (H >> 2) rows x (W >> 2) / 32 words, a word
// holding 32 pixels along x at 4 bits, counts saturating at 15: 128 rows x
// 4 words as built (slice_geometry.h). Stored one byte per pixel.
// Per event the hardware (rwSAE, 7 pipelined steps) writes the event's
// pixel in slice t, clears one word of slice t+3 (the next to be written;
// a counter of the address width, 1024 steps as built, so the 512-word
// spare slice is swept twice per counter period) and reads the ring around
// the event from slice t+1.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "reference/finding_log.h"
#include "reference/sfast_ring.h"
#include "reference/slice_geometry.h"

namespace edflow::ref {

class SfastSlice {
 public:
  static constexpr int kSlices = 4;

  explicit SfastSlice(SliceGeometry geometry = {});

  int rows() const { return rows_; }                // y >> 2 (array dim 1)
  int words() const { return cols_ / 32; }          // 32-pixel words along x >> 2
  int cols() const { return cols_; }
  int64_t words_per_slice() const { return int64_t{rows_} * words(); }

  // writeSFASTPix: saturating +1 at (x >> 2, y >> 2) of slice slot.
  void accumulate(uint32_t x, uint32_t y, uint8_t slot, FindingLog* log);
  // resetSFASTPix with its free-running counter: clears one word of slice
  // slot and advances the counter.
  void clear_next_word(uint8_t slot);
  // The thesis variant: the whole slot, when it becomes slice t.
  void clear_slot(uint8_t slot);
  // The ring around (x >> 2, y >> 2) in slice slot; coordinates wrap at the
  // address width like X_TYPE/Y_TYPE, pixels outside the array read 0 (the
  // C model reads out of bounds there; only border events, whose result is
  // unused).
  RingValues read_ring(uint32_t x, uint32_t y, uint8_t slot, std::span<const RingOffset> ring,
                       FindingLog* log) const;

  uint8_t pixel(uint8_t slot, int row, int col) const { return px_[at(slot, row, col)]; }
  uint32_t clear_counter() const { return clear_count_; }

 private:
  size_t at(uint8_t slot, uint32_t row, uint32_t col) const {
    return (static_cast<size_t>(slot & 3) * static_cast<size_t>(rows_) + row) *
               static_cast<size_t>(cols_) + col;
  }

  uint32_t mask_;
  int rows_, cols_;
  std::vector<uint8_t> px_;
  uint32_t clear_count_ = 0;  // ap_uint<10> resetCnt as built
};

}  // namespace edflow::ref
