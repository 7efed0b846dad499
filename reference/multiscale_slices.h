// The multiscale slice memory (§3.2.4, §6.4.1; HLS: glPLSlices,
// glPLSlicesScale1/2 with writePixScale*, resetPixScale* and readBlockCols*
// in abmofAccel.cpp). 4 slices x 3 scales of 4-bit saturating counts, one
// byte per pixel here; scale s is (W >> s) x (H >> s) pixels (512 x 512
// as built, slice_geometry.h) stored as columns of 32-pixel words along y,
// [slice][x][word]. Slice t (the write slot) takes
// the events, t+1 is the reference slice, t+2 the target slice and t+3 is
// cleared in the background, a few words per event (2 words per event and
// scale, 2 (b+2r) when the matcher runs), by a free-running 13-bit counter.
#pragma once
#include "common/param.h"
#include <array>
#include <cstdint>
#include <vector>

#include "reference/finding_log.h"
#include "reference/match_patch.h"
#include "reference/slice_geometry.h"

namespace edflow::ref {

// How an event changes its pixel: as built the polarity is ignored (+1,
// saturating at 15); the thesis option keeps it (§3.2.4): ON +1, OFF -1 in
// a signed 4-bit count saturating at -8 and +7.
enum class SlicePolarity : uint8_t { Ignore, Signed };

// How the spare slice (t+3) is emptied: as built a few words per event by a
// free-running counter (a slice can be reused before the sweep reaches all
// of it); the thesis variant clears it completely before it is written.
enum class SliceClear : uint8_t { Incremental, Full };
}  // namespace edflow::ref
template <>
struct edflow::EnumNames<edflow::ref::SlicePolarity> {
  static constexpr std::array<const char*, 2> names{"Ignore", "Signed"};
};
template <>
struct edflow::EnumNames<edflow::ref::SliceClear> {
  static constexpr std::array<const char*, 2> names{"Incremental", "Full"};
};
namespace edflow::ref {


class MultiscaleSlices {
 public:
  static constexpr int kSlices = 4;
  static constexpr int kScales = 3;  // as built, and the most the result word holds

  // scales: the scales 0 .. scales - 1 that exist (abmof.scales); the
  // missing coarser ones have no memory.
  explicit MultiscaleSlices(SlicePolarity polarity = SlicePolarity::Ignore,
                            SliceGeometry geometry = {}, int scales = kScales);
  const SliceGeometry& geometry() const { return geo_; }
  int scales() const { return scales_; }

  // writePixScale<s>: +1 (saturating at 15) at (x >> s, y >> s) of slot;
  // x, y are the event addresses (10 bits as built).
  void accumulate(int scale, uint8_t slot, uint32_t x, uint32_t y, bool on, FindingLog* log);
  // resetPixScale<s> n times with the scale's counter, on slot.
  void clear_next_words(int scale, uint8_t slot, int n);
  // The thesis's background clear (§6.4.1: a slice cleared in 4086 cycles,
  // so it is empty when it becomes slice t): every word of slot at scale.
  void clear_slot(int scale, uint8_t slot);
  // The first n words of slot at scale, in the order a clear state machine
  // sweeps the [x][word] address space (a clear cut short by a rotation).
  void clear_first_words(int scale, uint8_t slot, int64_t n);
  // readBlockCols<s>: RB from ref_slot around (x >> s, y >> s) and SA from
  // tag_slot around it moved by init; block side b, radius MatchPatch::kRadius.
  // Addresses wrap at the address width as in the hardware; a pixel outside the arrays
  // reads 0 and sets out_of_range (the C model reads out of bounds there).
  MatchPatch read_patch(int scale, uint8_t ref_slot, uint8_t tag_slot, uint32_t x, uint32_t y,
                        InitOffset init, int block, FindingLog* log) const;
  // The same into p, which must be a fresh MatchPatch or one that read_patch
  // filled before (a pooled or reused patch, not reset in between): the
  // columns past the new block are zeroed as far as the old one reached, so
  // p ends equal to a fresh read, byte for byte.
  void read_patch(int scale, uint8_t ref_slot, uint8_t tag_slot, uint32_t x, uint32_t y,
                  InitOffset init, int block, FindingLog* log, MatchPatch& p) const;

  // Cache hints that change no result: load the byte accumulate(scale,
  // slot, x, y) will update, and the RB columns read_patch will copy from
  // ref_slot around (x, y) (block side b). The ABMOF knows an event's
  // address and slot at the rotator (§6.4.3, PE 2), several PEs before its
  // rwSlices reads them; a pixel outside the arrays is not hinted.
  void prefetch_pixel(int scale, uint8_t slot, uint32_t x, uint32_t y) const;
  void prefetch_block(int scale, uint8_t ref_slot, uint32_t x, uint32_t y, int block) const;

  uint8_t pixel(int scale, uint8_t slot, int col, int row) const {
    return mem_[scale][index(scale, slot, col, row)];
  }
  uint32_t clear_counter(int scale) const { return clear_count_[scale]; }

 private:
  size_t index(int scale, uint8_t slot, int col, int row) const {
    const auto w = static_cast<size_t>(geo_.width(scale)), h = static_cast<size_t>(geo_.height(scale));
    return (static_cast<size_t>(slot & 3) * w + static_cast<size_t>(col)) * h +
           static_cast<size_t>(row);
  }
  // The slice column of RB column k, c = x - h + k: scales 0/1 address it
  // at c (address width) plus r; scale 2 at c + r: the same column unless
  // the address wraps.
  uint32_t ref_column(int scale, int c) const {
    const uint32_t mask = geo_.address_mask();
    return scale == 2 ? static_cast<uint32_t>(c + MatchPatch::kRadius) & mask
                      : (static_cast<uint32_t>(c) & mask) + MatchPatch::kRadius;
  }
  // Copies rows row0..row0+n-1 of a slot's columns into the kLanes lanes of
  // patch columns, zero past n (n <= kLanes) (multiscale_slices.cpp).
  template <int kLanes>
  struct ColumnReader;
  static constexpr size_t kReadPad = 64;  // bytes after each scale's array (ColumnReader)

  SlicePolarity polarity_;
  SliceGeometry geo_;
  int scales_;
  std::array<std::vector<uint8_t>, kScales> mem_;
  std::array<uint32_t, kScales> clear_count_{};  // ap_uint<13> resetCntScale<s>
  // The slot clear_next_words last cleared at each scale, and how many of
  // its words it has cleared since an event was last added there (at most
  // words(scale)): once that is all of them the slot is zero, and clearing
  // it again changes nothing (the sweep goes round a small scale every few
  // dense events, and every slice is swept many times between rotations).
  struct Swept {
    uint8_t slot = 0xff;
    uint32_t words = 0;
  };
  std::array<Swept, kScales> swept_{};
};

}  // namespace edflow::ref
