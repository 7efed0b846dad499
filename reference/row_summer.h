// RowSummer (§6.4.3 PE 5; HLS: accumulateStreamScale* in abmofAccel.cpp,
// including its minWide/min over y). Sums the b column results of one x
// offset into the 2r+1 block SADs, applies the density checks (a block with
// fewer than min_valid non-zero RB pixels, TB pixels or overlapping pixels
// gets SAD 0x7fff) and returns the first minimum over the y offsets.
// As built, scales 0 and 1 add the RB non-zero count inside the y loop
// (7 times per column group; the last group once per y offset so far), and
// the TB/overlap sums are 9 bits wide; both are switchable.
#pragma once
#include <cstdint>

#include "reference/col_sad.h"
#include "reference/finding_log.h"

namespace edflow::ref {

inline constexpr uint16_t kInvalidSad = 0x7fff;
inline constexpr uint8_t kNoOffset = 0x3f;  // "no minimum" offset code

struct RowSummerConfig {
  int block = 25;
  int min_valid = 6;                    // floor(fraction x b^2)
  bool zero_count_in_inner_loop = true; // as built at scales 0 and 1
  int npc = 3;                          // columns per hardware step (groups for the quirk)
  bool valid_count_9bit = true;         // as built
};

// What RowSummer accumulates over the b columns of one x offset: the block
// SAD, TB non-zero and overlap sums per y offset, and the RB non-zero
// pixels split at the last NPC column group (for the as-built quirk).
struct RowSums {
  uint32_t sad[kOffsets];
  uint32_t tag_nz[kOffsets];
  uint32_t overlap[kOffsets];
  uint32_t ref_nz_before_last;  // RB non-zero pixels in all but the last column group
  uint32_t ref_nz_last;         // ... in the last group
};

// The first column of the last NPC group (reOrderStreamScale* hands out
// NPC columns per step): columns from here on are the last group.
inline int last_group_start(int block, int npc) { return ((block - 1) / npc) * npc; }

// The RB count RowSummer::finish checks at y offset l: 7 before + (l + 1)
// last with the inner-loop quirk, the exact sum without.
inline uint32_t ref_counted(const RowSummerConfig& cfg, uint32_t before, uint32_t last, int l) {
  return cfg.zero_count_in_inner_loop ? kOffsets * before + static_cast<uint32_t>(l + 1) * last : before + last;
}
// Bit l: RowSummer::finish rejects y offset l for RB alone (ref_too_sparse).
inline uint32_t ref_sparse_offsets(const RowSummerConfig& cfg, uint32_t before, uint32_t last) {
  uint32_t sparse = 0;
  for (int l = 0; l < kOffsets; ++l)
    sparse |= uint32_t{ref_counted(cfg, before, last, l) < static_cast<uint32_t>(cfg.min_valid)} << l;
  return sparse;
}

struct RowMin {
  uint16_t sad = kInvalidSad;  // minimum block SAD over y offsets (0x7fff: all rejected)
  uint8_t y_index = 0;         // its y offset index 0..2r, first minimum wins
};

class RowSummer {
 public:
  explicit RowSummer(const RowSummerConfig& cfg) : cfg_(cfg) {}
  void reset();
  void add_column(int kx, const ColumnSads& c);
  // All b add_column calls of an x offset at once (the fused kernel's
  // sums, reference/block_sums.h), replacing what was accumulated.
  void load(const RowSums& s) { sums_ = s; }
  const RowSums& sums() const { return sums_; }
  // Block SADs after the checks (0x7fff where rejected), then the minimum.
  RowMin finish(FindingLog* log);
  // The same, offset by offset with ref_too_sparse (the form finish is
  // tested against: equal results, quirk counts and first-report order).
  RowMin finish_simple(FindingLog* log);
  const uint16_t* block_sads() const { return block_sad_; }

 private:
  bool ref_too_sparse(int l, FindingLog* log) const;
  RowSummerConfig cfg_;
  RowSums sums_{};
  uint16_t block_sad_[kOffsets]{};
};

}  // namespace edflow::ref
