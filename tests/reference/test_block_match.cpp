// Unit tests of the block matcher: ColSad against brute force, the tie
// rules, each density check, the as-built counter quirks, SAD work counts.
#include <gtest/gtest.h>

#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "reference/scale_matcher.h"

namespace edflow::ref {
namespace {

MatchPatch random_patch(int b, unsigned seed, int max_value = 15) {
  std::mt19937 rng(seed);
  MatchPatch p;
  p.block = b;
  for (int x = 0; x < b; ++x)
    for (int y = 0; y < b; ++y) p.ref[x][y] = static_cast<uint8_t>(rng() % (max_value + 1));
  for (int x = 0; x < b + 6; ++x)
    for (int y = 0; y < b + 6; ++y) p.tag[x][y] = static_cast<uint8_t>(rng() % (max_value + 1));
  return p;
}

TEST(ColSad, MatchesBruteForce) {
  for (int b : {7, 13, 25, 31}) {
    MatchPatch p = random_patch(b, 11u + static_cast<unsigned>(b), 3);  // many zeros
    for (int i = 0; i < 7; ++i) {
      ColumnSads c;
      col_sad(p.ref[2], p.tag[2 + i], b, false, &c);
      int rnz = 0;
      for (int j = 0; j < b; ++j) rnz += p.ref[2][j] != 0;
      EXPECT_EQ(c.ref_nonzero, rnz);
      for (int l = 0; l < 7; ++l) {
        int sad = 0, tnz = 0, ov = 0;
        for (int j = 0; j < b; ++j) {
          sad += std::abs(p.ref[2][j] - p.tag[2 + i][l + j]);
          tnz += p.tag[2 + i][l + j] != 0;
          ov += p.ref[2][j] != 0 && p.tag[2 + i][l + j] != 0;
        }
        EXPECT_EQ(c.sad[l], sad) << "b=" << b << " l=" << l;
        EXPECT_EQ(c.tag_nonzero[l], tnz);
        EXPECT_EQ(c.overlap[l], ov);
      }
    }
  }
}

TEST(ColSad, SignedCountsMatchBruteForce) {
  MatchPatch p = random_patch(13, 3u, 15);
  for (auto& col : p.ref)
    for (int j = 0; j < 13; ++j) col[j] = static_cast<uint8_t>(static_cast<int8_t>(col[j] - 8));
  for (auto& col : p.tag)
    for (int j = 0; j < 19; ++j) col[j] = static_cast<uint8_t>(static_cast<int8_t>(col[j] - 8));
  ColumnSads c;
  col_sad(p.ref[1], p.tag[4], 13, true, &c);
  for (int l = 0; l < 7; ++l) {
    int sad = 0;
    for (int j = 0; j < 13; ++j)
      sad += std::abs(int8_t(p.ref[1][j]) - int8_t(p.tag[4][l + j]));
    EXPECT_EQ(c.sad[l], sad);
  }
}

TEST(ScaleMatcher, FindsAKnownShift) {
  MatchPatch p = random_patch(13, 5u, 15);
  // Target = reference moved by (+2, -1): TB at offset (dx, dy) is SA[kx+3+dx][ky+3+dy].
  for (int x = 0; x < 13; ++x)
    for (int y = 0; y < 13; ++y) p.tag[x + 3 + 2][y + 3 - 1] = p.ref[x][y];
  RowSummerConfig cfg{13, 1, false, 1, true};
  ScaleMatch m = ScaleMatcher(cfg).match(p, nullptr, nullptr);
  EXPECT_EQ(m.min_sad, 0);
  EXPECT_EQ(m.dx(), 2);
  EXPECT_EQ(m.dy(), -1);
}

TEST(ScaleMatcher, TiesGoToTheFirstXThenTheFirstY) {
  MatchPatch p;
  p.block = 7;
  for (int x = 0; x < 7; ++x)
    for (int y = 0; y < 7; ++y) p.ref[x][y] = 5;
  for (int x = 0; x < 13; ++x)
    for (int y = 0; y < 13; ++y) p.tag[x][y] = 5;  // SAD 0 everywhere
  ScaleMatch m = ScaleMatcher(RowSummerConfig{7, 0, false, 1, true}).match(p, nullptr, nullptr);
  EXPECT_EQ(m.code, 0);  // x index 0, y index 0: offset (-3, -3)
  // Rows: a later x offset with an equal minimum does not replace an earlier one.
  FindStreamMin f;
  f.push(0, RowMin{9, 4});
  f.push(1, RowMin{3, 6});
  f.push(2, RowMin{3, 0});
  EXPECT_EQ(f.result().code, (6 << 3) | 1);
  EXPECT_EQ(f.result().min_sad, 3);
}

TEST(RowSummer, FirstMinimumOverY) {
  RowSummer r(RowSummerConfig{1, 0, false, 1, true});
  ColumnSads c{{8, 2, 5, 2, 9, 2, 7}, {1, 1, 1, 1, 1, 1, 1}, {1, 1, 1, 1, 1, 1, 1}, 1};
  r.reset();
  r.add_column(0, c);
  RowMin m = r.finish(nullptr);
  EXPECT_EQ(m.sad, 2);
  EXPECT_EQ(m.y_index, 1);
}

ColumnSads column(uint8_t ref_nz, uint8_t tag_nz, uint8_t overlap) {
  ColumnSads c{};
  for (int l = 0; l < kOffsets; ++l) {
    c.sad[l] = static_cast<uint16_t>(10 + l);
    c.tag_nonzero[l] = tag_nz;
    c.overlap[l] = overlap;
  }
  c.ref_nonzero = ref_nz;
  return c;
}

RowMin sum_columns(const RowSummerConfig& cfg, const ColumnSads& c, FindingLog* log = nullptr) {
  RowSummer r(cfg);
  r.reset();
  for (int kx = 0; kx < cfg.block; ++kx) r.add_column(kx, c);
  return r.finish(log);
}

TEST(DensityChecks, EachConditionRejectsOnItsOwn) {
  RowSummerConfig cfg{5, 6, false, 1, true};  // 5 columns, min 6 pixels
  EXPECT_EQ(sum_columns(cfg, column(2, 2, 2)).sad, 10 * 5);  // 10 of each: valid
  EXPECT_EQ(sum_columns(cfg, column(1, 2, 2)).sad, kInvalidSad);  // RB too sparse (5)
  EXPECT_EQ(sum_columns(cfg, column(2, 1, 2)).sad, kInvalidSad);  // TB too sparse
  EXPECT_EQ(sum_columns(cfg, column(2, 2, 1)).sad, kInvalidSad);  // overlap too small
}

TEST(DensityChecks, ZeroCountCountedSevenTimesAtScalesZeroAndOne) {
  // b = 25, NPC 3: columns 0..23 form 8 groups, column 24 the last group.
  RowSummerConfig quirk{25, 6, true, 3, true};
  RowSummerConfig fixed{25, 6, false, 3, true};
  RowSummer q(quirk), f(fixed);
  q.reset();
  f.reset();
  FindingLog log;
  for (int kx = 0; kx < 25; ++kx) {
    ColumnSads c = column(kx == 0 ? 1 : 0, 10, 10);  // one RB pixel in all
    q.add_column(kx, c);
    f.add_column(kx, c);
  }
  EXPECT_NE(q.finish(&log).sad, kInvalidSad);  // counted 7 x 1 = 7 >= 6: accepted
  EXPECT_EQ(f.finish(nullptr).sad, kInvalidSad);
  EXPECT_GT(log.count(Quirk::AbmofZeroCountChangedResult), 0u);
}

TEST(DensityChecks, LastGroupCountsOncePerYOffsetSoFar) {
  // Only column 24 (the last group) has RB pixels: 2 of them. At y index l
  // the hardware has added them l + 1 times: 2, 4, 6 ... so l = 0, 1 fail.
  RowSummerConfig quirk{25, 6, true, 3, true};
  RowSummer q(quirk);
  q.reset();
  for (int kx = 0; kx < 25; ++kx) q.add_column(kx, column(kx == 24 ? 2 : 0, 10, 10));
  q.finish(nullptr);
  EXPECT_EQ(q.block_sads()[0], kInvalidSad);
  EXPECT_EQ(q.block_sads()[1], kInvalidSad);
  EXPECT_NE(q.block_sads()[2], kInvalidSad);
}

TEST(DensityChecks, NineBitValidCountersWrap) {
  RowSummerConfig quirk{25, 200, false, 3, true};
  RowSummerConfig fixed{25, 200, false, 3, false};
  FindingLog log;
  EXPECT_EQ(sum_columns(quirk, column(25, 25, 25), &log).sad, kInvalidSad);  // 625 -> 113
  EXPECT_NE(sum_columns(fixed, column(25, 25, 25)).sad, kInvalidSad);
  EXPECT_GT(log.count(Quirk::AbmofValidCount9BitWrap), 0u);
}

TEST(ScaleMatcher, SadWorkCountsMatchTheThesis) {
  uint32_t total = 0, computed = 0;
  for (auto [b, npc] : {std::pair{25, 3}, std::pair{13, 1}, std::pair{7, 1}}) {
    ScaleWork w;
    MatchPatch p = random_patch(b, 1u);
    ScaleMatcher(RowSummerConfig{b, 0, false, npc, true}).match(p, nullptr, &w);
    total += w.sad_ops;
    computed += w.sad_ops_computed;
  }
  EXPECT_EQ(total, 41307u);     // §6.6 footnote 3
  EXPECT_EQ(computed, 43757u);  // scale 0 computes 27 columns per offset (NPC 3)
}

// finish (the offsets' checks at once, quirks counted after the loop)
// against finish_simple on random sums: the same block SADs, minimum,
// quirk counts and order of first reports. Counts near the thresholds and
// past 511 make every check and quirk happen.
TEST(RowSummer, FinishEqualsSimple) {
  std::mt19937 rng(8);
  const auto near = [&](uint32_t limit) { return static_cast<uint32_t>(rng() % (limit + 1)); };
  for (int i = 0; i < 4000; ++i) {
    const RowSummerConfig cfg{static_cast<int>(1 + 2 * (rng() % 15)), static_cast<int>(rng() % 12),
                              rng() % 2 == 0, static_cast<int>(1 + rng() % 3), rng() % 2 == 0};
    RowSums s{};
    const uint32_t wide = rng() % 4 == 0 ? 600 : 12;  // sometimes past 9 bits
    for (int l = 0; l < kOffsets; ++l) {
      s.sad[l] = near(3) == 0 ? 5 : near(4000);  // ties for the first minimum
      s.tag_nz[l] = near(wide);
      s.overlap[l] = near(wide);
    }
    s.ref_nz_before_last = rng() % 3 == 0 ? 0 : near(8);
    s.ref_nz_last = rng() % 3 == 0 ? 0 : near(8);
    std::vector<std::string> fast_order, simple_order;
    FindingLog fast_log([&](const Finding& f) { fast_order.push_back(f.code); });
    FindingLog simple_log([&](const Finding& f) { simple_order.push_back(f.code); });
    RowSummer fast(cfg), simple(cfg);
    fast.load(s);
    simple.load(s);
    const RowMin a = fast.finish(&fast_log), b = simple.finish_simple(&simple_log);
    ASSERT_EQ(a.sad, b.sad) << i;
    ASSERT_EQ(a.y_index, b.y_index) << i;
    for (int l = 0; l < kOffsets; ++l) ASSERT_EQ(fast.block_sads()[l], simple.block_sads()[l]) << i;
    for (Quirk q : {Quirk::AbmofValidCount9BitWrap, Quirk::AbmofZeroCountInInnerLoop,
                    Quirk::AbmofZeroCountChangedResult})
      ASSERT_EQ(fast_log.count(q), simple_log.count(q)) << i;
    ASSERT_EQ(fast_order, simple_order) << i;
    EXPECT_EQ(fast.finish(nullptr).sad, a.sad);  // no log: the same result
  }
}

// ScaleMatcher::find_min (all 49 block SADs at once, quirks counted per
// scale) against its definition, RowSummer::finish_simple per x offset into
// FindStreamMin: the same match, quirk counts and order of first reports,
// with fresh logs (every quirk new: the row path) and with logs kept across
// scales (the counted path). Ties, SADs at and past 0x7fff and past 16 bits,
// counts near the thresholds and past 9 bits; now and then rows whose RB
// counts differ (not from block_sums: the row path). With the portable
// form and, where the CPU has it, the AVX2 one.
void expect_find_min_equals_rows() {
  std::mt19937 rng(21);
  const auto near = [&](uint32_t limit) { return static_cast<uint32_t>(rng() % (limit + 1)); };
  std::vector<std::string> kept_fast_order, kept_simple_order;
  FindingLog kept_fast([&](const Finding& f) { kept_fast_order.push_back(f.code); });
  FindingLog kept_simple([&](const Finding& f) { kept_simple_order.push_back(f.code); });
  int found = 0;
  for (int n = 0; n < 6000; ++n) {
    const RowSummerConfig cfg{static_cast<int>(1 + 2 * (rng() % 15)), static_cast<int>(rng() % 40),
                              rng() % 2 == 0, static_cast<int>(1 + rng() % 3), rng() % 2 == 0};
    RowSums sums[kOffsets]{};
    const uint32_t wide = rng() % 4 == 0 ? 600 : 40;  // sometimes past 9 bits
    const uint32_t before = rng() % 3 == 0 ? 0 : near(8), last = rng() % 3 == 0 ? 0 : near(8);
    for (auto& s : sums) {
      for (int l = 0; l < kOffsets; ++l) {
        const uint32_t pick = near(15);
        s.sad[l] = pick == 0 ? 5 : pick == 1 ? 0x7fff + near(2) : pick == 2 ? 0x10000 + near(9) : near(4000);
        s.tag_nz[l] = near(wide);
        s.overlap[l] = near(wide);
      }
      s.ref_nz_before_last = before;
      s.ref_nz_last = last;
    }
    if (rng() % 16 == 0) sums[1 + rng() % 6].ref_nz_last += 1;
    const bool keep = n % 2 == 1;
    std::vector<std::string> fast_order, simple_order;
    FindingLog fresh_fast([&](const Finding& f) { fast_order.push_back(f.code); });
    FindingLog fresh_simple([&](const Finding& f) { simple_order.push_back(f.code); });
    FindingLog& fast_log = keep ? kept_fast : fresh_fast;
    FindingLog& simple_log = keep ? kept_simple : fresh_simple;
    const ScaleMatcher matcher(cfg);
    const ScaleMatch a = matcher.find_min(sums, &fast_log);
    RowSummer rows(cfg);
    FindStreamMin fmin;
    for (int i = 0; i < kOffsets; ++i) {
      rows.load(sums[i]);
      fmin.push(i, rows.finish_simple(&simple_log));
    }
    const ScaleMatch e = fmin.result();
    ASSERT_EQ(a.min_sad, e.min_sad) << n;
    ASSERT_EQ(a.code, e.code) << n;
    found += e.found();
    for (Quirk q : {Quirk::AbmofValidCount9BitWrap, Quirk::AbmofZeroCountInInnerLoop,
                    Quirk::AbmofZeroCountChangedResult})
      ASSERT_EQ(fast_log.count(q), simple_log.count(q)) << n;
    ASSERT_EQ(fast_order, simple_order) << n;
    ASSERT_EQ(kept_fast_order, kept_simple_order) << n;
    const ScaleMatch r = matcher.find_min_by_rows(sums, nullptr), none = matcher.find_min(sums, nullptr);
    ASSERT_EQ(r.code, e.code) << n;
    ASSERT_EQ(none.code, e.code) << n;
    ASSERT_EQ(none.min_sad, e.min_sad) << n;
  }
  EXPECT_GT(found, 1000);
  EXPECT_LT(found, 5000);
  for (Quirk q : {Quirk::AbmofValidCount9BitWrap, Quirk::AbmofZeroCountInInnerLoop,
                  Quirk::AbmofZeroCountChangedResult})
    EXPECT_GT(kept_fast.count(q), 0u);
}

TEST(ScaleMatcher, FindMinEqualsRowSummerAndFindStreamMin) {
  const BlockSumKernel dflt = block_sum_kernel();
  for (auto kernel : {BlockSumKernel::Portable, BlockSumKernel::Avx2}) {
    if (!set_block_sum_kernel(kernel)) continue;
    SCOPED_TRACE(block_sum_kernel_name(kernel));
    expect_find_min_equals_rows();
  }
  set_block_sum_kernel(dflt);
}

}  // namespace
}  // namespace edflow::ref
