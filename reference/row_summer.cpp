#include "reference/row_summer.h"

#include <algorithm>

namespace edflow::ref {

void RowSummer::reset() { sums_ = RowSums{}; }

void RowSummer::add_column(int kx, const ColumnSads& c) {
  for (int l = 0; l < kOffsets; ++l) {
    sums_.sad[l] += c.sad[l];
    sums_.tag_nz[l] += c.tag_nonzero[l];
    sums_.overlap[l] += c.overlap[l];
  }
  (kx >= last_group_start(cfg_.block, cfg_.npc) ? sums_.ref_nz_last : sums_.ref_nz_before_last) +=
      c.ref_nonzero;
}

bool RowSummer::ref_too_sparse(int l, FindingLog* log) const {
  uint32_t exact = sums_.ref_nz_before_last + sums_.ref_nz_last;
  if (!cfg_.zero_count_in_inner_loop) return exact < static_cast<uint32_t>(cfg_.min_valid);
  // accumulateStreamScale0/1 add the group's count once per y offset: 7 times
  // for every earlier group, l + 1 times for the last group when checking l.
  uint32_t counted = kOffsets * sums_.ref_nz_before_last + static_cast<uint32_t>(l + 1) * sums_.ref_nz_last;
  bool rejected = counted < static_cast<uint32_t>(cfg_.min_valid);
  if (exact != counted) note(log, Quirk::AbmofZeroCountInInnerLoop);
  if (!rejected && exact < static_cast<uint32_t>(cfg_.min_valid))
    note(log, Quirk::AbmofZeroCountChangedResult);
  return rejected;
}

RowMin RowSummer::finish(FindingLog* log) {
  const uint32_t minv = static_cast<uint32_t>(cfg_.min_valid);
  // (SAD << 3) | y index: the smallest key is the first minimum over y, found
  // without a data-dependent branch per offset.
  uint32_t best = ~0u;
  for (int l = 0; l < kOffsets; ++l) {
    uint32_t tnz = sums_.tag_nz[l], ov = sums_.overlap[l];
    if (tnz > 511 || ov > 511) {
      note(log, Quirk::AbmofValidCount9BitWrap);
      if (cfg_.valid_count_9bit) tnz &= 511, ov &= 511;
    }
    const bool outlier = ref_too_sparse(l, log) | (tnz < minv) | (ov < minv);
    block_sad_[l] = outlier ? kInvalidSad : static_cast<uint16_t>(sums_.sad[l]);
    best = std::min(best, uint32_t{block_sad_[l]} << 3 | static_cast<uint32_t>(l));
  }
  return RowMin{static_cast<uint16_t>(best >> 3), static_cast<uint8_t>(best & 7)};
}

}  // namespace edflow::ref
