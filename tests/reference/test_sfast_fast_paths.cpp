// The SFAST fast paths equal the hardware-shaped loops they replace, on
// random inputs: rank_ring (nibble counts) == rank_ring_simple (n^2
// compares), detect_streak (ring bitmasks) == detect_streak_simple (step by
// step, arc by arc) for every ring size, threshold, streak range and NPC,
// and SfastSlice::read_ring's interior path == the pixels at the ring's
// offsets (with the range rule at the border).
#include <gtest/gtest.h>

#include <random>

#include "reference/sfast_as_built.h"

namespace edflow::ref {
namespace {

// A ring of n 4-bit counts: mostly few distinct values (plateaus and ties,
// as real rings), sometimes any 0..15, sometimes a raised arc.
RingValues random_ring(std::mt19937& rng, int n) {
  RingValues r;
  r.size = static_cast<uint8_t>(n);
  const int kind = static_cast<int>(rng() % 4);
  const int lo = static_cast<int>(rng() % 16), hi = static_cast<int>(rng() % 16);
  const int arc_start = static_cast<int>(rng() % 12), arc_len = static_cast<int>(rng() % 12);
  for (int i = 0; i < n; ++i) {
    int v = 0;
    if (kind == 0) v = static_cast<int>(rng() % 16);
    if (kind == 1) v = rng() % 3 == 0 ? hi : lo;
    if (kind == 2) v = static_cast<int>(rng() % 3);  // near-empty slice
    if (kind == 3) v = ((i - arc_start + 12) % 12 < arc_len ? hi : lo) + static_cast<int>(rng() % 2);
    r.v[static_cast<size_t>(i)] = static_cast<uint8_t>(std::min(v, 15));
  }
  return r;
}

void expect_ranks_equal(const RingRanks& a, const RingRanks& e, const RingValues& ring) {
  ASSERT_EQ(a.size, e.size);
  for (int i = 0; i < kMaxRingSize; ++i) {
    ASSERT_EQ(a.rank[static_cast<size_t>(i)], e.rank[static_cast<size_t>(i)]) << "position " << i << " value " << int(ring.v[static_cast<size_t>(i)]);
    ASSERT_EQ(a.sorted[static_cast<size_t>(i)], e.sorted[static_cast<size_t>(i)]) << "sorted " << i;
  }
}

TEST(SfastFastPaths, RankRingEqualsTheComparisonLoop) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 20000; ++trial) {
    const int n = static_cast<int>(rng() % (kMaxRingSize + 1));  // 0 .. 12
    const RingValues ring = random_ring(rng, n);
    expect_ranks_equal(rank_ring(ring), rank_ring_simple(ring), ring);
  }
  // Values a 4-bit slice never holds take the comparison loop.
  RingValues wide;
  wide.size = 12;
  for (int i = 0; i < 12; ++i) wide.v[static_cast<size_t>(i)] = static_cast<uint8_t>(i % 2 ? 200 : 16 + i);
  expect_ranks_equal(rank_ring(wide), rank_ring_simple(wide), wide);
}

// detect_streak and its step-by-step form on `r` with random threshold,
// arc lengths and NPC; the NPC drawn, for the caller's checks.
struct BothForms {
  StreakResult fast, simple;
  int npc;
};
BothForms both_streak_forms(const RingRanks& r, std::mt19937& rng) {
  const int thr = static_cast<int>(rng() % 8);
  const int min_len = 1 + static_cast<int>(rng() % 11);
  const int max_len = 1 + static_cast<int>(rng() % 11);
  const int npc = 1 + static_cast<int>(rng() % 6);
  return {detect_streak(r, thr, min_len, max_len, npc), detect_streak_simple(r, thr, min_len, max_len, npc), npc};
}

TEST(SfastFastPaths, DetectStreakEqualsTheStepByStepLoop) {
  std::mt19937 rng(88);
  int corners = 0, later_step = 0;
  for (int trial = 0; trial < 40000; ++trial) {
    const int n = trial % 3 == 0 ? kInnerRingSize : trial % 3 == 1 ? kOuterRingSize
                                                  : static_cast<int>(rng() % (kMaxRingSize + 1));
    RingRanks r;
    if (trial % 5 == 4) {  // any ranks and sorted values, not only consistent ones
      r.size = static_cast<uint8_t>(n);
      for (auto& v : r.rank) v = static_cast<uint8_t>(rng() % 16);
      for (auto& v : r.sorted) v = static_cast<uint8_t>(rng() % 16);
    } else {
      r = rank_ring(random_ring(rng, n));
    }
    const auto [fast, simple, npc] = both_streak_forms(r, rng);
    ASSERT_EQ(fast.corner, simple.corner) << "trial " << trial;
    ASSERT_EQ(fast.size, simple.size) << "trial " << trial;
    ASSERT_EQ(fast.start, simple.start) << "trial " << trial << " n " << n << " npc " << npc;
    corners += simple.corner;
    later_step += simple.corner && simple.start >= npc;
  }
  EXPECT_GT(corners, 2500);     // the cases reach the corner branch often
  EXPECT_GT(later_step, 1000);  // and arcs beyond the first step
}

// detect_streak's rank test (one SSE2 compare of the 12 ranks, the bytes
// after them masked off) on ranks of any byte value, above n and above 127
// (signed compares would fail there).
TEST(SfastFastPaths, DetectStreakOnAnyRankBytes) {
  std::mt19937 rng(8888);
  int corners = 0;
  for (int trial = 0; trial < 40000; ++trial) {
    RingRanks r;
    r.size = static_cast<uint8_t>(1 + rng() % kMaxRingSize);
    for (auto& v : r.rank) v = static_cast<uint8_t>(trial % 2 ? rng() % 256 : rng() % (r.size + 2));
    for (auto& v : r.sorted) v = static_cast<uint8_t>(rng() % 256);
    const auto [fast, simple, npc] = both_streak_forms(r, rng);
    ASSERT_EQ(fast, simple) << "trial " << trial;
    corners += simple.corner;
  }
  EXPECT_GT(corners, 2000);
}

TEST(SfastFastPaths, RingReadEqualsThePixelsAtTheOffsets) {
  SfastSlice s;
  std::mt19937 rng(888);
  for (int k = 0; k < 60000; ++k)
    s.accumulate(static_cast<uint32_t>(rng() % 512), static_cast<uint32_t>(rng() % 512),
                 static_cast<uint8_t>(rng() % 4), nullptr);
  int outside = 0;
  for (uint32_t y = 0; y < 1024; y += 3)
    for (uint32_t x = 0; x < 1024; x += 5)
      for (std::span<const RingOffset> ring : {std::span<const RingOffset>(kOuterRing),
                                               std::span<const RingOffset>(kInnerRing)}) {
        const uint8_t slot = static_cast<uint8_t>((x + y) & 3);
        FindingLog log;
        const RingValues v = s.read_ring(x, y, slot, ring, &log);
        ASSERT_EQ(v.size, ring.size());
        const int cx = static_cast<int>(x >> 2), cy = static_cast<int>(y >> 2);
        bool out = false;
        for (size_t i = 0; i < ring.size(); ++i) {
          const int col = (cx + ring[i].dx) & 1023, row = (cy + ring[i].dy) & 1023;
          const bool in = col < s.cols() && row < s.rows();
          out |= !in;
          ASSERT_EQ(v.v[i], in ? s.pixel(slot, row, col) : 0) << x << "," << y << " #" << i;
        }
        EXPECT_EQ(log.count(Quirk::SfastRingReadOutOfRange) > 0, out) << x << "," << y;
        outside += out;
      }
  EXPECT_GT(outside, 1000);
}

}  // namespace
}  // namespace edflow::ref
