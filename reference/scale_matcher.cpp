#include "reference/scale_matcher.h"

#include <algorithm>
#include <bit>
#include <cstring>

namespace edflow::ref {

ScaleMatch ScaleMatcher::match(const MatchPatch& patch, FindingLog* log, ScaleWork* work) const {
  BlockMin k;
  if (block_min(patch, cfg_, &k)) return finish(find_min(patch, k, log), log, work);
  RowSums sums[kOffsets];
  block_sums(patch, cfg_, sums);
  return finish(find_min(sums, log), log, work);
}

ScaleMatch ScaleMatcher::match_simple(const MatchPatch& patch, FindingLog* log, ScaleWork* work) const {
  RowSums sums[kOffsets];
  block_sums_simple(patch, cfg_, sums);
  return finish(find_min(sums, log), log, work);
}

ScaleMatch ScaleMatcher::finish(const ScaleMatch m, FindingLog* log, ScaleWork* work) const {
  const int b = cfg_.block;
  // reOrderStreamScale0 hands out NPC columns at a time: at the last x
  // offsets the padding columns index past the b + 2r target columns.
  const int padded_cols = ((b + cfg_.npc - 1) / cfg_.npc) * cfg_.npc;
  if (padded_cols + kOffsets - 1 > b + 2 * MatchPatch::kRadius)
    note(log, Quirk::AbmofReorderReadOutOfRange);
  if (work) {
    work->sad_ops = static_cast<uint32_t>(b * b * kOffsets * kOffsets);
    work->sad_ops_computed = static_cast<uint32_t>(padded_cols * b * kOffsets * kOffsets);
  }
  return m;
}

ScaleMatch ScaleMatcher::find_min_by_rows(const RowSums sums[kOffsets], FindingLog* log) const {
  RowSummer rows(cfg_);
  FindStreamMin fmin;
  for (int i = 0; i < kOffsets; ++i) {
    rows.load(sums[i]);
    fmin.push(i, rows.finish(log));
  }
  return fmin.result();
}

namespace {

#define EDFLOW_INLINE inline __attribute__((always_inline))

// The 7 y offsets of a RowSums field in lanes 0-6; lane 7 holds the next
// field's first value (inside RowSums) and is ignored. GCC vector
// extensions: the same code is two SSE2 registers per row, or one AVX2
// (no function takes or returns one: their ABI differs between the two).
using Lanes = uint32_t __attribute__((vector_size(32)));

struct MinKey {
  uint32_t key = ~0u;      // smallest block SAD << 6 | x << 3 | y
  bool past_9_bits = false;  // a TB or overlap count > 511 at some offset
};

// RowSummer::finish's block SADs of every row (rejected: bit l of sparse,
// or a TB or overlap count below min_valid after the 9-bit wrap) as keys
// block SAD << 6 | x << 3 | y: the smallest is FindStreamMin's first
// minimum over x of the rows' first minima over y.
EDFLOW_INLINE MinKey min_key(const RowSums sums[kOffsets], const RowSummerConfig& cfg, uint32_t sparse) {
  const Lanes lane = {0, 1, 2, 3, 4, 5, 6, 7};
  const Lanes rejected = (Lanes{} + ((sparse | 0x80u) >> lane & 1u)) != 0u;  // lane 7: never an offset
  const uint32_t wrap = cfg.valid_count_9bit ? 511u : ~0u, minv = static_cast<uint32_t>(cfg.min_valid);
  Lanes best = Lanes{} + ~0u, xy = lane, seen = Lanes{};
  for (int i = 0; i < kOffsets; ++i) {
    Lanes tnz, ov, sad;
    std::memcpy(&tnz, sums[i].tag_nz, sizeof tnz);
    std::memcpy(&ov, sums[i].overlap, sizeof ov);
    std::memcpy(&sad, sums[i].sad, sizeof sad);
    seen |= tnz | ov;
    tnz &= wrap;
    ov &= wrap;
    const Lanes valid = tnz < ov ? tnz : ov;
    const Lanes bad = rejected | Lanes(valid < minv);
    const Lanes key = (bad ? Lanes{} + kInvalidSad : sad & 0xffffu) << 6 | xy;
    best = key < best ? key : best;
    xy += 8u;
  }
  MinKey m;
  for (int l = 0; l < kOffsets; ++l) {
    m.key = std::min(m.key, best[l]);
    m.past_9_bits |= seen[l] > 511u;
  }
  return m;
}

MinKey min_key_portable(const RowSums sums[kOffsets], const RowSummerConfig& cfg, uint32_t sparse) {
  return min_key(sums, cfg, sparse);
}
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
__attribute__((target("avx2"))) MinKey min_key_avx2(const RowSums sums[kOffsets], const RowSummerConfig& cfg,
                                                     uint32_t sparse) {
  return min_key(sums, cfg, sparse);
}
#else
MinKey min_key_avx2(const RowSums sums[kOffsets], const RowSummerConfig& cfg, uint32_t sparse) {
  return min_key(sums, cfg, sparse);
}
#endif

// Bits l of RowSummer::finish's RB check: rejected, the inner-loop count
// differs from the exact one, and that changed the outcome.
struct RefChecks {
  uint32_t sparse = 0, miscounted = 0, changed = 0;
};
RefChecks ref_checks(const RowSummerConfig& cfg, uint32_t before, uint32_t last) {
  const uint32_t minv = static_cast<uint32_t>(cfg.min_valid), exact = before + last;
  RefChecks c;
  for (int l = 0; l < kOffsets; ++l) {
    const uint32_t counted = ref_counted(cfg, before, last, l);
    c.sparse |= uint32_t{counted < minv} << l;  // ref_sparse_offsets
    c.miscounted |= uint32_t{exact != counted} << l;
    c.changed |= uint32_t{counted >= minv && exact < minv} << l;
  }
  return c;
}

// Reports find_min's three quirks, n[q] times each (9-bit wrap, the inner
// loop's zero count, the result it changed), unless one of them would be
// its log's first report: that one, with its detail, is the row path's to
// make (find_min_by_rows); then nothing is reported and false returned.
inline bool report_min_quirks(FindingLog& log, uint32_t wraps, const RefChecks& c) {
  constexpr Quirk quirks[3] = {Quirk::AbmofValidCount9BitWrap, Quirk::AbmofZeroCountInInnerLoop,
                               Quirk::AbmofZeroCountChangedResult};
  const uint64_t n[3] = {wraps, uint64_t{kOffsets} * static_cast<uint64_t>(std::popcount(c.miscounted)),
                         uint64_t{kOffsets} * static_cast<uint64_t>(std::popcount(c.changed))};
  for (int q = 0; q < 3; ++q)
    if (n[q] > 0 && log.count(quirks[q]) == 0) return false;
  for (int q = 0; q < 3; ++q) log.report(quirks[q], n[q]);
  return true;
}

// FindStreamMin starts at 0x7fff: no block at or above it wins.
ScaleMatch match_of(uint32_t key) {
  ScaleMatch m;
  if ((key >> 6) < kInvalidSad) {
    m.min_sad = static_cast<uint16_t>(key >> 6);
    m.code = static_cast<uint8_t>((key & 7) << 3 | (key >> 3 & 7));
  }
  return m;
}

// Offsets where a valid count passed 9 bits, over all rows (rare: only
// where min_key saw one).
uint32_t count_9bit_wraps(const RowSums sums[kOffsets]) {
  uint32_t n = 0;
  for (int i = 0; i < kOffsets; ++i)
    for (int l = 0; l < kOffsets; ++l) n += sums[i].tag_nz[l] > 511 || sums[i].overlap[l] > 511;
  return n;
}

}  // namespace

ScaleMatch ScaleMatcher::find_min(const RowSums sums[kOffsets], FindingLog* log) const {
  // RB does not move with the x offset: its counts, and so RowSummer's RB
  // check and its two quirks, are the same in every row (block_sums forms
  // them once); sums from elsewhere take the row path.
  const uint32_t before = sums[0].ref_nz_before_last, last = sums[0].ref_nz_last;
  for (int i = 1; i < kOffsets; ++i)
    if (sums[i].ref_nz_before_last != before || sums[i].ref_nz_last != last) return find_min_by_rows(sums, log);
  // Bit l: RowSummer::finish's sparse, miscounted and changed at y offset l.
  const RefChecks c = ref_checks(cfg_, before, last);
  const MinKey k = block_sum_kernel() == BlockSumKernel::Portable ? min_key_portable(sums, cfg_, c.sparse)
                                                                  : min_key_avx2(sums, cfg_, c.sparse);
  if (log && !report_min_quirks(*log, k.past_9_bits ? count_9bit_wraps(sums) : 0, c))
    return find_min_by_rows(sums, log);
  return match_of(k.key);
}

ScaleMatch ScaleMatcher::find_min(const MatchPatch& patch, const BlockMin& k, FindingLog* log) const {
  // A quirk's first report takes the row path, from the stored sums (once
  // per quirk and log; the same kernel, so the sums the key came from).
  if (log && !report_min_quirks(*log, k.wraps_9bit, ref_checks(cfg_, k.ref_nz_before_last, k.ref_nz_last))) {
    RowSums sums[kOffsets];
    block_sums(patch, cfg_, sums);
    return find_min(sums, log);
  }
  return match_of(k.key);
}

InitOffset get_init_offset_for_next_scale(const ScaleMatch& m, InitOffset current, FindingLog* log) {
  if (!m.found()) note(log, Quirk::AbmofInvalidScaleSeedsNext);
  return InitOffset{2 * (m.dx() + current.dx), 2 * (m.dy() + current.dy)};
}

}  // namespace edflow::ref
