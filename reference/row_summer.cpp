#include "reference/row_summer.h"

#include <algorithm>
#include <bit>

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
  const uint32_t wrap = cfg_.valid_count_9bit ? 511u : ~0u;
  // ref_too_sparse for every l at once: the RB count checked at offset l is
  // 7 before + (l + 1) last with the inner-loop quirk, the exact sum without.
  const uint32_t before = sums_.ref_nz_before_last, last = sums_.ref_nz_last;
  const uint32_t exact = before + last;
  const bool quirk = cfg_.zero_count_in_inner_loop;
  // Bit l: the quirk happened at offset l; reported after the loop.
  uint32_t wrapped = 0, miscounted = 0, changed = 0;
  uint32_t best = ~0u;  // (SAD << 3) | y index, as in finish_simple
  for (int l = 0; l < kOffsets; ++l) {
    const uint32_t tnz = sums_.tag_nz[l], ov = sums_.overlap[l];
    const uint32_t counted = quirk ? kOffsets * before + static_cast<uint32_t>(l + 1) * last : exact;
    const bool sparse = counted < minv;
    wrapped |= uint32_t{tnz > 511 || ov > 511} << l;
    miscounted |= uint32_t{exact != counted} << l;
    changed |= uint32_t{!sparse && exact < minv} << l;
    const bool outlier = sparse | ((tnz & wrap) < minv) | ((ov & wrap) < minv);
    block_sad_[l] = outlier ? kInvalidSad : static_cast<uint16_t>(sums_.sad[l]);
    best = std::min(best, uint32_t{block_sad_[l]} << 3 | static_cast<uint32_t>(l));
  }
  if (log) {
    // In the order finish_simple reports them first: by the first offset,
    // then wrap, miscount, change as within one offset.
    constexpr Quirk quirks[3] = {Quirk::AbmofValidCount9BitWrap, Quirk::AbmofZeroCountInInnerLoop,
                                 Quirk::AbmofZeroCountChangedResult};
    uint32_t at[3] = {wrapped, miscounted, changed};
    for (;;) {
      int next = -1;  // the quirk left whose first offset is lowest
      for (int i = 0; i < 3; ++i)
        if (at[i] && (next < 0 || std::countr_zero(at[i]) < std::countr_zero(at[next]))) next = i;
      if (next < 0) break;
      log->report(quirks[next], static_cast<uint64_t>(std::popcount(at[next])));
      at[next] = 0;
    }
  }
  return RowMin{static_cast<uint16_t>(best >> 3), static_cast<uint8_t>(best & 7)};
}

RowMin RowSummer::finish_simple(FindingLog* log) {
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
