#include "reference/scale_matcher.h"

namespace edflow::ref {

ScaleMatch ScaleMatcher::match(const MatchPatch& patch, FindingLog* log, ScaleWork* work) const {
  RowSums sums[kOffsets];
  block_sums(patch, cfg_, sums);
  return finish(sums, log, work);
}

ScaleMatch ScaleMatcher::match_simple(const MatchPatch& patch, FindingLog* log, ScaleWork* work) const {
  RowSums sums[kOffsets];
  block_sums_simple(patch, cfg_, sums);
  return finish(sums, log, work);
}

ScaleMatch ScaleMatcher::finish(const RowSums sums[kOffsets], FindingLog* log, ScaleWork* work) const {
  const int b = cfg_.block;
  RowSummer rows(cfg_);
  FindStreamMin fmin;
  for (int i = 0; i < kOffsets; ++i) {
    rows.load(sums[i]);
    fmin.push(i, rows.finish(log));
  }
  // reOrderStreamScale0 hands out NPC columns at a time: at the last x
  // offsets the padding columns index past the b + 2r target columns.
  const int padded_cols = ((b + cfg_.npc - 1) / cfg_.npc) * cfg_.npc;
  if (padded_cols + kOffsets - 1 > b + 2 * MatchPatch::kRadius)
    note(log, Quirk::AbmofReorderReadOutOfRange);
  if (work) {
    work->sad_ops = static_cast<uint32_t>(b * b * kOffsets * kOffsets);
    work->sad_ops_computed = static_cast<uint32_t>(padded_cols * b * kOffsets * kOffsets);
  }
  return fmin.result();
}

InitOffset get_init_offset_for_next_scale(const ScaleMatch& m, InitOffset current, FindingLog* log) {
  if (!m.found()) note(log, Quirk::AbmofInvalidScaleSeedsNext);
  return InitOffset{2 * (m.dx() + current.dx), 2 * (m.dy() + current.dy)};
}

}  // namespace edflow::ref
