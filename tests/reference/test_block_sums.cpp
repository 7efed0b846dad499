// The fused block-match kernel (block_sums) equals the per-column path that
// mirrors the HLS (col_sad per column pair, RowSummer::add_column): the
// RowSums of every x offset, and through RowSummer's checks the match, the
// ScaleWork and every FindingLog quirk count. Every block size 1..31, NPC
// 1..4, unsigned and signed counts, dense to empty patches, both as-built
// counter settings, stale data outside the block; with each kernel the CPU
// has (SSE2 and, where supported, AVX2 and AVX-512).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "reference/scale_matcher.h"

namespace edflow::ref {
namespace {

MatchPatch patch(int b, unsigned seed, bool signed_counts, int zero_share_pct, bool stale) {
  std::mt19937 rng(seed);
  MatchPatch p;
  p.block = b;
  p.signed_counts = signed_counts;
  auto value = [&]() -> uint8_t {
    if (static_cast<int>(rng() % 100) < zero_share_pct) return 0;
    if (signed_counts) return static_cast<uint8_t>(rng());  // any int8, -128 included
    return static_cast<uint8_t>(1 + rng() % 255);
  };
  const int area = b + 2 * MatchPatch::kRadius;
  for (int x = 0; x < MatchPatch::kMaxBlock; ++x)
    for (int y = 0; y < MatchPatch::kRefStride; ++y)
      p.ref[x][y] = x < b && y < b ? value() : stale ? static_cast<uint8_t>(rng()) : 0;
  for (int x = 0; x < MatchPatch::kMaxArea; ++x)
    for (int y = 0; y < MatchPatch::kTagStride; ++y)
      p.tag[x][y] = x < area && y < area ? value() : stale ? static_cast<uint8_t>(rng()) : 0;
  return p;
}

bool cpu_has_avx512_kernel() {
  const auto dflt = block_sum_kernel();
  const bool has = set_block_sum_kernel(BlockSumKernel::Avx512);
  set_block_sum_kernel(dflt);
  return has;
}

std::vector<BlockSumKernel> kernels() {
  std::vector<BlockSumKernel> k{BlockSumKernel::Portable};
  const auto dflt = block_sum_kernel();
  for (auto fast : {BlockSumKernel::Avx2, BlockSumKernel::Avx512})
    if (set_block_sum_kernel(fast)) k.push_back(fast);
  set_block_sum_kernel(dflt);
  return k;
}

struct KernelScope {
  explicit KernelScope(BlockSumKernel k) : saved(block_sum_kernel()) { EXPECT_TRUE(set_block_sum_kernel(k)); }
  ~KernelScope() { set_block_sum_kernel(saved); }
  BlockSumKernel saved;
};

const char* name(BlockSumKernel k) { return block_sum_kernel_name(k); }

void expect_sums_equal(const RowSums& a, const RowSums& e, int i) {
  for (int l = 0; l < kOffsets; ++l) {
    ASSERT_EQ(a.sad[l], e.sad[l]) << "i=" << i << " l=" << l;
    ASSERT_EQ(a.tag_nz[l], e.tag_nz[l]) << "i=" << i << " l=" << l;
    ASSERT_EQ(a.overlap[l], e.overlap[l]) << "i=" << i << " l=" << l;
  }
  ASSERT_EQ(a.ref_nz_before_last, e.ref_nz_before_last) << "i=" << i;
  ASSERT_EQ(a.ref_nz_last, e.ref_nz_last) << "i=" << i;
}

void expect_logs_equal(const FindingLog& a, const FindingLog& e) {
  for (size_t q = 0; q < static_cast<size_t>(Quirk::kCount); ++q) {
    ASSERT_EQ(a.count(static_cast<Quirk>(q)), e.count(static_cast<Quirk>(q))) << quirk_info(static_cast<Quirk>(q)).code;
    ASSERT_EQ(a.first_event(static_cast<Quirk>(q)), e.first_event(static_cast<Quirk>(q)));
  }
}

TEST(BlockSums, EqualsTheColumnPathOnEveryConfiguration) {
  uint64_t quirks[static_cast<size_t>(Quirk::kCount)] = {};
  uint64_t matches = 0, found = 0;
  for (auto kernel : kernels()) {
    SCOPED_TRACE(name(kernel));
    const KernelScope scope(kernel);
    unsigned seed = 1;
    for (int b = 1; b <= MatchPatch::kMaxBlock; ++b)
      for (bool sgn : {false, true})
        for (int zeros : {0, 50, 90, 99})
          for (bool stale : {false, true}) {
            const MatchPatch p = patch(b, seed++, sgn, zeros, stale);
            for (int npc = 1; npc <= 4; ++npc)
              for (bool inner : {false, true})
                for (bool nine : {false, true})
                  for (int min_valid : {0, 1, 6, 40, 300}) {
                    SCOPED_TRACE(testing::Message() << "b=" << b << " signed=" << sgn << " zeros=" << zeros
                                                    << " stale=" << stale << " npc=" << npc << " inner=" << inner
                                                    << " 9bit=" << nine << " min_valid=" << min_valid);
                    const RowSummerConfig cfg{b, min_valid, inner, npc, nine};
                    RowSums fast[kOffsets], simple[kOffsets];
                    block_sums(p, cfg, fast);
                    block_sums_simple(p, cfg, simple);
                    for (int i = 0; i < kOffsets; ++i) expect_sums_equal(fast[i], simple[i], i);
                    if (testing::Test::HasFatalFailure()) return;

                    const ScaleMatcher matcher(cfg);
                    FindingLog log_fast, log_simple;
                    log_fast.set_event(static_cast<int64_t>(seed), 10);
                    log_simple.set_event(static_cast<int64_t>(seed), 10);
                    ScaleWork w_fast, w_simple;
                    const ScaleMatch a = matcher.match(p, &log_fast, &w_fast);
                    const ScaleMatch e = matcher.match_simple(p, &log_simple, &w_simple);
                    ASSERT_EQ(a.min_sad, e.min_sad);
                    ASSERT_EQ(a.code, e.code);
                    ASSERT_EQ(w_fast.sad_ops, w_simple.sad_ops);
                    ASSERT_EQ(w_fast.sad_ops_computed, w_simple.sad_ops_computed);
                    expect_logs_equal(log_fast, log_simple);
                    if (testing::Test::HasFatalFailure()) return;
                    for (size_t q = 0; q < static_cast<size_t>(Quirk::kCount); ++q)
                      quirks[q] += log_fast.count(static_cast<Quirk>(q));
                    ++matches;
                    found += a.found();
                  }
          }
  }
  // The cases above reach every quirk the block match can note, and both
  // outcomes of a match, so the comparison covers them.
  for (Quirk q : {Quirk::AbmofValidCount9BitWrap, Quirk::AbmofZeroCountInInnerLoop,
                  Quirk::AbmofZeroCountChangedResult, Quirk::AbmofReorderReadOutOfRange})
    EXPECT_GT(quirks[static_cast<size_t>(q)], 0u) << quirk_info(q).code;
  EXPECT_GT(found, 0u);
  EXPECT_LT(found, matches);
}

// Stale bytes outside the block and the search area change nothing.
TEST(BlockSums, IgnoresDataOutsideTheBlock) {
  for (auto kernel : kernels()) {
    SCOPED_TRACE(name(kernel));
    const KernelScope scope(kernel);
    for (int b : {7, 13, 16, 17, 25, 31}) {
      const MatchPatch clean = patch(b, 7u, false, 30, false);
      MatchPatch dirty = clean;
      std::mt19937 rng(9);
      for (int x = 0; x < MatchPatch::kMaxBlock; ++x)
        for (int y = 0; y < MatchPatch::kRefStride; ++y)
          if (x >= b || y >= b) dirty.ref[x][y] = static_cast<uint8_t>(1 + rng() % 255);
      for (int x = 0; x < MatchPatch::kMaxArea; ++x)
        for (int y = 0; y < MatchPatch::kTagStride; ++y)
          if (x >= b + 6 || y >= b + 6) dirty.tag[x][y] = static_cast<uint8_t>(1 + rng() % 255);
      const RowSummerConfig cfg{b, 6, true, 3, true};
      RowSums a[kOffsets], e[kOffsets];
      block_sums(dirty, cfg, a);
      block_sums_simple(clean, cfg, e);
      for (int i = 0; i < kOffsets; ++i) expect_sums_equal(a[i], e[i], i);
    }
  }
}

// block_min (the fused kernel's minimum, where the kernel has one) equals
// the minimum, 9-bit wrap count and RB counts of the column path's sums:
// every block size, both count kinds, dense (counts past 511) to empty.
TEST(BlockSums, FusedMinimumEqualsTheColumnPath) {
  int fused = 0;
  for (auto kernel : kernels()) {
    SCOPED_TRACE(name(kernel));
    const KernelScope scope(kernel);
    unsigned seed = 100;
    for (int b = 1; b <= MatchPatch::kMaxBlock; ++b)
      for (bool sgn : {false, true})
        for (int zeros : {0, 20, 60, 95})
          for (bool stale : {false, true}) {
            const MatchPatch p = patch(b, seed++, sgn, zeros, stale);
            for (int min_valid : {0, 6, 300})
              for (bool inner : {false, true})
                for (bool nine : {false, true}) {
                  SCOPED_TRACE(testing::Message() << "b=" << b << " signed=" << sgn << " zeros=" << zeros
                                                  << " min_valid=" << min_valid << " inner=" << inner << " 9bit=" << nine);
                  const RowSummerConfig cfg{b, min_valid, inner, 3, nine};
                  BlockMin k;
                  if (!block_min(p, cfg, &k)) {
                    ASSERT_NE(kernel, BlockSumKernel::Avx512);  // the kernel with the fused form
                    continue;
                  }
                  ++fused;
                  RowSums s[kOffsets];
                  block_sums_simple(p, cfg, s);
                  uint32_t wraps = 0;
                  for (int i = 0; i < kOffsets; ++i)
                    for (int l = 0; l < kOffsets; ++l) wraps += s[i].tag_nz[l] > 511 || s[i].overlap[l] > 511;
                  const ScaleMatch e = ScaleMatcher(cfg).find_min_by_rows(s, nullptr);
                  const bool found = (k.key >> 6) < kInvalidSad;
                  ASSERT_EQ(found, e.found());
                  if (found) {
                    ASSERT_EQ(k.key >> 6, e.min_sad);
                    ASSERT_EQ((k.key & 7) << 3 | (k.key >> 3 & 7), e.code);
                  }
                  ASSERT_EQ(k.wraps_9bit, wraps);
                  ASSERT_EQ(k.ref_nz_before_last, s[0].ref_nz_before_last);
                  ASSERT_EQ(k.ref_nz_last, s[0].ref_nz_last);
                }
          }
  }
  if (cpu_has_avx512_kernel()) {
    EXPECT_GT(fused, 0);
  }
}

// A shifted copy of RB inside SA is found with SAD 0 by both kernels.
TEST(BlockSums, FindsAKnownShiftWithEitherKernel) {
  for (auto kernel : kernels()) {
    SCOPED_TRACE(name(kernel));
    const KernelScope scope(kernel);
    for (int b : {7, 13, 25}) {
      MatchPatch p = patch(b, 3u, false, 40, false);
      for (int x = 0; x < b; ++x)
        for (int y = 0; y < b; ++y) p.tag[x + 3 - 1][y + 3 + 2] = p.ref[x][y];
      const ScaleMatch m = ScaleMatcher(RowSummerConfig{b, 1, false, 1, true}).match(p, nullptr, nullptr);
      EXPECT_EQ(m.min_sad, 0) << "b=" << b;
      EXPECT_EQ(m.dx(), -1);
      EXPECT_EQ(m.dy(), 2);
    }
  }
}

// What the CPU reports, asked here independently of the kernel selection.
bool cpu_has(BlockSumKernel k) {
#if defined(__SSE2__) && defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  __builtin_cpu_init();
  if (k == BlockSumKernel::Avx2) return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("popcnt");
  if (k == BlockSumKernel::Avx512)
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
           __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512vpopcntdq") &&
           __builtin_cpu_supports("avx512vbmi");
  return true;
#else
  return k == BlockSumKernel::Portable;
#endif
}

TEST(BlockSums, AvxKernelsOnlyWhereTheCpuHasThem) {
  const auto dflt = block_sum_kernel();
  for (auto fast : {BlockSumKernel::Avx2, BlockSumKernel::Avx512}) {
    SCOPED_TRACE(name(fast));
    ASSERT_TRUE(set_block_sum_kernel(BlockSumKernel::Portable));
    const bool has = set_block_sum_kernel(fast);
    EXPECT_EQ(has, cpu_has(fast));
    EXPECT_EQ(block_sum_kernel(), has ? fast : BlockSumKernel::Portable);
  }
  EXPECT_TRUE(set_block_sum_kernel(BlockSumKernel::Portable));
  EXPECT_EQ(block_sum_kernel(), BlockSumKernel::Portable);
  set_block_sum_kernel(dflt);
}

// The default is the widest kernel the CPU has.
TEST(BlockSums, DefaultIsTheWidestKernelTheCpuHas) {
  const auto dflt = block_sum_kernel();
  const auto k = kernels();
  EXPECT_EQ(dflt, k.back()) << name(dflt) << " vs " << name(k.back());
}

}  // namespace
}  // namespace edflow::ref
