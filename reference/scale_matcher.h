// One scale's block matcher: ColSad -> RowSummer -> FindStreamMin over the
// full (2r+1)^2 search (§6.4.3 PEs 4-6; HLS: colStreamToColSumScale*,
// accumulateStreamScale*, findStreamMinScale*). x offsets outer, y offsets
// inner, first minimum wins in that order.
#pragma once
#include <cstdint>

#include "reference/block_sums.h"
#include "reference/find_stream_min.h"
#include "reference/finding_log.h"
#include "reference/match_patch.h"

namespace edflow::ref {

// Work of one scale on one event, for the timing and power models.
struct ScaleWork {
  uint32_t sad_ops = 0;           // |RB - TB| terms that enter a block SAD: b^2 (2r+1)^2
  uint32_t sad_ops_computed = 0;  // including the NPC padding columns the hardware also computes
  uint16_t columns = 0;           // columns read from slice memory (b + 2r)
  uint16_t words_read = 0;        // BRAM words read: event pixel + 2 per RB/SA column
  uint16_t words_written = 0;     // the event pixel's word
  uint16_t words_cleared = 0;     // background clear of slice t+3
};

class ScaleMatcher {
 public:
  explicit ScaleMatcher(const RowSummerConfig& cfg) : cfg_(cfg) {}
  // The fused kernel's sums (reference/block_sums.h) through RowSummer's
  // checks and FindStreamMin.
  ScaleMatch match(const MatchPatch& patch, FindingLog* log, ScaleWork* work) const;
  // The same, column by column as the PEs pass them (col_sad, then
  // RowSummer::add_column): what match() is tested against.
  ScaleMatch match_simple(const MatchPatch& patch, FindingLog* log, ScaleWork* work) const;
  const RowSummerConfig& config() const { return cfg_; }

  // RowSummer's checks and FindStreamMin on the sums of the 7 x offsets:
  // the 49 block SADs checked and their first minimum (x, then y) found at
  // once, the quirks counted per scale. Where a quirk is seen for the first
  // time in log it takes the row path below, so the first reports keep
  // their order and counts.
  ScaleMatch find_min(const RowSums sums[kOffsets], FindingLog* log) const;
  // The same x offset by x offset (RowSummer::finish, FindStreamMin::push).
  ScaleMatch find_min_by_rows(const RowSums sums[kOffsets], FindingLog* log) const;

 private:
  // find_min from block_min's result (the fused kernel); the rare cases
  // that need the sums recompute them with block_sums.
  ScaleMatch find_min(const MatchPatch& patch, const BlockMin& k, FindingLog* log) const;
  // The match's quirk and work counts.
  ScaleMatch finish(ScaleMatch m, FindingLog* log, ScaleWork* work) const;
  RowSummerConfig cfg_;
};

// getInitOffsetForNextScale1/0WithSelect: the next scale's initial offset is
// twice (this scale's offset plus this scale's initial offset). A code of
// 0x3f (no minimum) decodes as offset (+4, +4), i.e. +8 px at the next scale.
InitOffset get_init_offset_for_next_scale(const ScaleMatch& m, InitOffset current, FindingLog* log);

}  // namespace edflow::ref
