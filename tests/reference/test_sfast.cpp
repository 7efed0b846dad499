// Unit tests of the SFAST stages: ring extraction, ranking, each condition.
#include <gtest/gtest.h>

#include "reference/sfast_as_built.h"

namespace edflow::ref {
namespace {

RingValues ring_of(std::initializer_list<int> vals) {
  RingValues r;
  for (int v : vals) r.v[r.size++] = static_cast<uint8_t>(v);
  return r;
}

TEST(SfastRanker, TiesShareRankAndSortIsStable) {
  RingRanks r = rank_ring(ring_of({5, 1, 5, 0, 9, 1, 1, 1, 1, 1, 1, 1}));
  EXPECT_EQ(r.rank[0], 9);  // 9 values strictly below 5
  EXPECT_EQ(r.rank[2], 9);
  EXPECT_EQ(r.rank[3], 0);
  EXPECT_EQ(r.rank[1], 1);
  EXPECT_EQ(r.rank[4], 11);
  EXPECT_EQ(r.sorted[0], 0);
  EXPECT_EQ(r.sorted[11], 9);
  EXPECT_EQ(r.sorted[10], 5);
}

TEST(SfastStreak, GapMustExceedThreshold) {
  // A 4-pixel arc at 7 against 3: gap 4 > thr 3 passes, against 4 it fails.
  RingRanks pass = rank_ring(ring_of({7, 7, 7, 7, 3, 3, 3, 3, 3, 3, 3, 3}));
  StreakResult s = detect_streak(pass, 3, 3, 11);
  EXPECT_TRUE(s.corner);
  EXPECT_EQ(s.size, 4);
  EXPECT_EQ(s.start, 0);
  RingRanks fail = rank_ring(ring_of({7, 7, 7, 7, 4, 4, 4, 4, 4, 4, 4, 4}));
  EXPECT_FALSE(detect_streak(fail, 3, 3, 11).corner);
}

TEST(SfastStreak, ArcWrapsAroundTheRing) {
  RingRanks r = rank_ring(ring_of({9, 9, 0, 0, 0, 0, 0, 0, 0, 0, 9, 9}));
  StreakResult s = detect_streak(r, 3, 3, 11);
  EXPECT_TRUE(s.corner);
  EXPECT_EQ(s.size, 4);
  EXPECT_EQ(s.start, 10);  // group 8..11, position 10
}

TEST(SfastStreak, LongestStreakHasAUniqueStart) {
  // At most s pixels can rank >= n - s (each has n - s strictly smaller
  // ones), so for a length there is one start at most, and the hardware's
  // group/position priorities never choose. A plateau of 5 with a step of 2
  // inside: lengths 3 (the 9s) and 5 (9s and 5s) both pass; 5 is kept.
  RingRanks r = rank_ring(ring_of({0, 0, 0, 5, 9, 9, 9, 5, 0, 0, 0, 0}));
  StreakResult s = detect_streak(r, 3, 3, 11);
  EXPECT_EQ(s.size, 5);
  EXPECT_EQ(s.start, 3);
  EXPECT_EQ(detect_streak(r, 3, 3, 4).size, 3);  // capped at 4: the 3 nines
  EXPECT_EQ(detect_streak(r, 3, 3, 4).start, 4);
}

TEST(SfastStreak, EmptyRingIsNoCorner) {
  RingValues empty;
  EXPECT_FALSE(detect_streak(rank_ring(empty), 3, 3, 11).corner);
}

TEST(SfastCondition2, RejectsLongAndStraightArcs) {
  StreakResult s{true, 11, 0};
  EXPECT_FALSE(condition2(s, kOuterRing));  // s = n - 1
  // Length 3 from (0,2) to (2,1): |dx| = 2 > 0, |dy| = 1 > 0: accepted.
  EXPECT_TRUE(condition2(StreakResult{true, 3, 0}, kOuterRing));
  // Length 4 from (0,2) to (2,0): even, needs > 1: |dx| 2, |dy| 2: accepted.
  EXPECT_TRUE(condition2(StreakResult{true, 4, 0}, kOuterRing));
  // Length 7 from (2,1) to (-1,-2)... start 2 end 8: (2,1) -> (-2,-1): accepted.
  EXPECT_TRUE(condition2(StreakResult{true, 7, 2}, kOuterRing));
  // Length 7 from (0,2) to (0,-2): dx equal: rejected (a straight edge).
  EXPECT_FALSE(condition2(StreakResult{true, 7, 0}, kOuterRing));
  // Length 6 from (1,2) to (0,-2): |dx| = 1 <= 1 for even: rejected.
  EXPECT_FALSE(condition2(StreakResult{true, 6, 1}, kOuterRing));
  EXPECT_FALSE(condition2(StreakResult{false, 0, 0}, kOuterRing));
}

TEST(SfastSlice, SaturatesAt15AndClearsWords) {
  SfastSlice s;
  for (int i = 0; i < 20; ++i) s.accumulate(40, 44, 1, nullptr);
  EXPECT_EQ(s.pixel(1, 11, 10), 15);
  // One free-running counter sweeps row-major, word 0 of row 0 first: after
  // 44 steps (on another slice) the next step clears row 11, word 0.
  for (int i = 0; i < 4 * 11; ++i) s.clear_next_word(2);
  EXPECT_EQ(s.pixel(1, 11, 10), 15);  // other slice untouched
  s.clear_next_word(1);
  EXPECT_EQ(s.pixel(1, 11, 10), 0);
  EXPECT_EQ(s.clear_counter(), 45u);
}

TEST(SfastSlice, RingReadsInHardwareOrder) {
  SfastSlice s;
  // Put a distinct count on each outer ring pixel around coarse (20, 20).
  for (int k = 0; k < kOuterRingSize; ++k)
    for (int n = 0; n <= k; ++n)
      s.accumulate(static_cast<uint32_t>((20 + kOuterRing[k].dx) * 4),
                   static_cast<uint32_t>((20 + kOuterRing[k].dy) * 4), 0, nullptr);
  RingValues r = s.read_ring(80, 80, 0, kOuterRing, nullptr);
  ASSERT_EQ(r.size, kOuterRingSize);
  for (int k = 0; k < kOuterRingSize; ++k) EXPECT_EQ(r.v[k], k + 1);
}

TEST(SfastSlice, BorderRingReadIsAFinding) {
  SfastSlice s;
  FindingLog log;
  s.read_ring(0, 0, 0, kOuterRing, &log);
  EXPECT_GT(log.count(Quirk::SfastRingReadOutOfRange), 0u);
}

TEST(SfastAsBuilt, FirstEventAndBorderAreNeverChecked) {
  SfastAsBuilt sf;
  EXPECT_FALSE(sf.process(Event{0, 100, 100, 1}).work.checked);  // t = 0
  EXPECT_TRUE(sf.process(Event{5, 100, 100, 1}).work.checked);
  SfastResult b = sf.process(Event{6, 15, 100, 1});  // x >> 2 = 3 < 4
  EXPECT_TRUE(b.pre.border);
  EXPECT_FALSE(b.work.checked);
  EXPECT_EQ(sf.status().events_out, 6u);  // the doubled counter
}

TEST(SfastAsBuilt, EventsOutCountsOnceWhenFixed) {
  SfastConfig c;
  c.events_out_doubled = false;
  SfastAsBuilt sf(c);
  sf.process(Event{1, 100, 100, 1});
  sf.process(Event{2, 100, 100, 1});
  EXPECT_EQ(sf.status().events_out, 2u);
}

TEST(SfastAsBuilt, ConfigRegisterModes) {
  SfastAsBuilt sf;
  sf.set_config(1u);  // every event a corner
  SfastResult r = sf.process(Event{1, 100, 100, 1});
  EXPECT_TRUE(r.corner);
  EXPECT_EQ(sf.status().corners, 0u);  // the counter counts real corners only
  sf.set_config(2u);  // filter mode: a non-corner is not forwarded
  EXPECT_FALSE(sf.process(Event{2, 100, 100, 1}).forwarded);
  sf.set_config((9u << 8) | 4u);  // threshold 9 from bits 15:8
  sf.process(Event{3, 100, 100, 1});
  EXPECT_EQ(sf.status().threshold, 9u);
}

// Counts 10 at the given coarse offsets around coarse (40, 30) in the slice
// that becomes the reference after a timeout rotation, then one event there.
SfastResult corner_probe(SfastAsBuilt& s, std::initializer_list<RingOffset> pixels) {
  for (int k = 0; k < 10; ++k)
    for (RingOffset o : pixels) s.process(Event{1 + k, uint16_t(4 * (40 + o.dx)), uint16_t(4 * (30 + o.dy)), 1});
  return s.process(Event{300000, 160, 120, 1});
}

TEST(SfastAsBuilt, InnerAndOuterNeedsBothRings) {
  SfastConfig c;
  c.rings = SfastRings::InnerAndOuter;
  // A filled 3x3 blob with the event at its corner: a corner on both rings.
  std::initializer_list<RingOffset> blob{{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {2, 1}, {0, 2}, {1, 2}, {2, 2}};
  SfastAsBuilt outer1, both1(c);
  SfastResult o = corner_probe(outer1, blob);
  EXPECT_TRUE(o.corner);
  EXPECT_EQ(o.outer.size, 4);
  EXPECT_EQ(o.outer.start, 0);
  EXPECT_TRUE(corner_probe(both1, blob).corner);
  // Only the outer arc (0,2) (1,2) (2,1) (2,0): the inner ring sees nothing.
  std::initializer_list<RingOffset> arc{{0, 2}, {1, 2}, {2, 1}, {2, 0}};
  SfastAsBuilt outer2, both2(c);
  EXPECT_TRUE(corner_probe(outer2, arc).corner);
  SfastResult b = corner_probe(both2, arc);
  EXPECT_FALSE(b.inner_corner);
  EXPECT_FALSE(b.corner);
  EXPECT_EQ(b.work.ring_pixels_read, 20);
}

TEST(SfastConfig, ImpossibleValuesNameTheParameter) {
  SfastConfig c;
  try {
    c.threshold = 300;
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sfast.threshold"), std::string::npos);
  }
  c.outer_min_streak = 9;
  c.outer_max_streak = 5;
  EXPECT_THROW(SfastAsBuilt{c}, std::invalid_argument);
}

}  // namespace
}  // namespace edflow::ref
