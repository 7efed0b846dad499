// The exact per-value counts behind a Distribution (sim/value_counts.h):
// the grid fast path (GridValueCounts) gives the same counts as the simple
// table (ValueCounts) and as a std::map, on streams shaped like the
// platform's (II on a clock grid with a tail of input gaps, a link's byte
// time that is no clock period, values off any grid, zeros, huge values),
// and a Distribution's percentiles and histogram come from those counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "sim/stats.h"
#include "sim/value_counts.h"

using namespace edflow::sim;

namespace {

using Counts = std::map<uint64_t, uint64_t>;

template <class C>
Counts collect(const C& c) {
  Counts out;
  c.for_each([&](uint64_t v, uint64_t n) {
    EXPECT_EQ(out.count(v), 0u) << "value " << v << " listed twice";
    out[v] += n;
  });
  EXPECT_EQ(out.size(), c.size());
  return out;
}

// Feeds the same stream to the three and compares them.
template <class Gen>
uint64_t check_agree(Gen&& next, size_t n) {
  Counts ref;
  ValueCounts simple;
  GridValueCounts grid;
  for (size_t i = 0; i < n; ++i) {
    const uint64_t v = next();
    ++ref[v];
    simple.add(v);
    grid.add(v);
  }
  EXPECT_EQ(collect(simple), ref);
  EXPECT_EQ(collect(grid), ref);
  EXPECT_EQ(grid.total(), n);  // a Distribution's count
  return grid.step();
}

}  // namespace

TEST(ValueCounts, GridAndTableAgreeOnAClockGridWithATailOfGaps) {
  std::mt19937_64 rng(1);
  const uint64_t period = 10'000;  // 100 MHz in ps
  size_t i = 0;
  auto next = [&] {
    if (i++ < 1000) return period * (1 + rng() % 40);  // the step is learnt here
    const uint64_t r = rng() % 100;
    if (r < 60) return period * (1 + rng() % 40);           // busy: small II
    if (r < 70) return period * (1 + rng() % 3000);         // beyond the dense array
    if (r < 95) return period * 1 + (rng() % 7) * 16'667;   // off the grid
    return rng() % 1'000'000'000;                           // input gaps, any value
  };
  // The values off the clock grid below the array's end refine the step
  // down to gcd(10,000, 16,667) = 1: no fast path left, still exact.
  EXPECT_EQ(check_agree(next, 200'000), 1u);
}

TEST(ValueCounts, LearnsAByteTimeThatIsNoClockPeriod) {
  std::mt19937_64 rng(2);
  auto next = [&] { return 50'000 * (1 + rng() % 120); };  // a link: 50 ns per byte
  EXPECT_EQ(check_agree(next, 50'000), 50'000u);
}

TEST(ValueCounts, AStepLearntTooCoarseIsRefinedAndStaysExact) {
  std::mt19937_64 rng(3);
  size_t i = 0;
  // The first values are all multiples of 40,000: that is the step learnt.
  auto coarse = [&] { return 40'000 * (1 + rng() % 50); };
  EXPECT_EQ(check_agree(coarse, 1000), 40'000u);
  // Then odd multiples of 10,000 too: the step is refined (the counts
  // already in the array move with it).
  auto finer = [&] { return i++ < 1000 ? coarse() : 10'000 * (rng() % 600); };
  EXPECT_EQ(check_agree(finer, 30'000), 10'000u);
  // Values far beyond the array never refine it.
  i = 0;
  auto gaps = [&] { return i++ < 1000 ? coarse() : 40'000 * 5000 + rng() % 1'000'000; };
  EXPECT_EQ(check_agree(gaps, 30'000), 40'000u);
}

TEST(ValueCounts, ZerosHugeValuesAndFewDistinctValues) {
  std::mt19937_64 rng(4);
  auto huge = [&] {
    const uint64_t r = rng() % 4;
    return r == 0 ? 0 : r == 1 ? UINT64_MAX - rng() % 20 : (uint64_t{1} << 62) * (rng() % 3);
  };
  check_agree(huge, 10'000);
  // Under 16 values: learnt once they cost 4096 table lookups, and not before.
  auto few = [&] { return 10'000 * (rng() % 5); };
  EXPECT_EQ(check_agree(few, 1'000), 0u);
  EXPECT_EQ(check_agree(few, 10'000), 10'000u);
  auto turns = [&, k = 0]() mutable { return 10'000 * (1 + k++ % 4); };  // a packer's 1-4 cycles
  EXPECT_EQ(check_agree(turns, 100'000), 10'000u);
  auto odd_step = [&] { return 16'667 * (rng() % 2000); };  // an odd step, most beyond the array
  EXPECT_EQ(check_agree(odd_step, 50'000), 16'667u);
}

TEST(ValueCounts, ValuesOffAnEvenStepMissTheGrid) {
  // The grid test is one multiply and rotate (GridValueCounts::add): a
  // value off the step 10,000 = 625 << 4 either has a low bit set (it
  // comes out on top) or, a multiple of 16, is no multiple of 625. Fewer
  // than 16 distinct such values below the array's end, so the step is
  // not refined and every one of them must miss the array; the same
  // values beyond the array's end, and a period above it, too.
  std::mt19937_64 rng(6);
  const uint64_t period = 10'000;
  const uint64_t end = period * GridValueCounts::kDenseSlots;
  const uint64_t off[] = {1, 8, 16, 5'000, 9'984, period * 3 + 2, period * 7 + 4'992};
  size_t i = 0;
  auto next = [&] {
    if (i++ < 1000) return period * (1 + rng() % 40);  // the step is learnt here
    const uint64_t r = rng() % 4;
    if (r == 0) return period * (rng() % GridValueCounts::kDenseSlots);
    if (r == 1) return off[rng() % std::size(off)];
    if (r == 2) return end + off[rng() % std::size(off)];
    return end * (1 + rng() % 3) + period * (rng() % 3);
  };
  EXPECT_EQ(check_agree(next, 50'000), period);
}

TEST(ValueCounts, RunsOfOneValueAreCountedInFullWhereverTheyEnd) {
  // A latency: one value for a while, then another, on the clock grid and
  // off it (the table counts a run off the grid without a lookup, also
  // across the learning of the step); the counts are read in the middle
  // of a run too (check_agree reads them after the last sample).
  std::mt19937_64 rng(5);
  uint64_t v = 0;
  size_t left = 0;
  auto runs = [&] {
    if (left == 0) {
      v = rng() % 8 ? 10'000 * (1 + rng() % 40) : rng() % 1'000'000;
      left = 1 + rng() % 30;
    }
    --left;
    return v;
  };
  check_agree(runs, 3);  // inside the first run
  check_agree(runs, 100'000);
  // Before and after the step is learnt, the same value all along.
  auto one = [] { return uint64_t{30'000}; };
  check_agree(one, 1);
  check_agree(one, 10'000);
}

TEST(ValueCounts, DistributionPercentilesComeFromTheExactCounts) {
  StatGroup g("test.value_counts.dist");
  Distribution& d = g.distribution("ii", "cycles", "", 10'000.0);
  // 1..100 cycles once each, then 5000 cycles (off the dense array) 10 times.
  for (uint64_t k = 1; k <= 100; ++k) d.sample(k * 10'000);
  for (int i = 0; i < 10; ++i) d.sample(5000 * 10'000);
  EXPECT_EQ(d.count(), 110u);
  EXPECT_DOUBLE_EQ(d.min(), 1.0);
  EXPECT_DOUBLE_EQ(d.max(), 5000.0);
  EXPECT_DOUBLE_EQ(d.percentile(0.50), 55.0);
  EXPECT_DOUBLE_EQ(d.percentile(0.95), 5000.0);
  const auto h = d.histogram();
  ASSERT_EQ(h.size(), 101u);
  EXPECT_TRUE(std::is_sorted(h.begin(), h.end()));
  EXPECT_EQ(h.front(), (std::pair<double, uint64_t>{1.0, 1}));
  EXPECT_EQ(h.back(), (std::pair<double, uint64_t>{5000.0, 10}));
  // The least and greatest are read from the counts: an empty one says 0.
  Distribution& e = g.distribution("empty", "cycles", "", 10'000.0);
  EXPECT_EQ(e.min(), 0.0);
  EXPECT_EQ(e.max(), 0.0);
  e.sample(0);
  e.sample(UINT64_MAX);
  EXPECT_EQ(e.min(), 0.0);
  EXPECT_DOUBLE_EQ(e.max(), UINT64_MAX / 10'000.0);
}

// A Distribution keeps no running sum: its mean's sum is read from the
// counts (value times count, modulo 2^128 as a running sum). The same
// double as the running sum's, for samples on the grid, off it, beyond the
// array and large enough that the sum needs more than 64 bits.
TEST(ValueCounts, DistributionMeanEqualsTheRunningSums) {
  std::mt19937_64 rng(11);
  StatGroup g("test.value_counts.mean");
  const char* const names[] = {"d0", "d1", "d2", "d3"};
  for (int run = 0; run < 4; ++run) {
    Distribution& d = g.distribution(names[run], "cycles", "", 10'000.0);
    unsigned __int128 sum = 0;
    uint64_t n = 0;
    EXPECT_EQ(d.mean(), 0.0);
    for (int i = 0; i < 20'000; ++i) {
      const uint64_t r = rng() % 100;
      uint64_t v = (1 + rng() % 8) * 10'000;                  // on the grid
      if (r < 10) v = rng() % 5'000'000;                        // off it
      else if (r < 12) v = (2000 + rng() % 100) * 10'000;       // beyond the array
      else if (run == 3 && r < 14) v = UINT64_MAX - rng() % 7;  // a sum past 64 bits
      d.sample(v);
      sum += v;
      ++n;
    }
    EXPECT_EQ(d.count(), n);
    EXPECT_EQ(d.mean(), static_cast<double>(sum) / n / 10'000.0) << "run " << run;
  }
}

// Counts read between samples: counts, size, total, least and greatest
// agree with the simple table whenever they are read (in the middle of a
// run of one value, between values taking turns, across the learning of
// the step), and reading changes nothing. Written for a run cache (the
// run's count kept in the object, flushed into the array when the value
// changes), which these tests caught when its count was left out of a
// reader, left out of the relearning or counted twice; it was not kept
// (a starved PE's II changes on most items: it cost more than it saved),
// the tests stay for whatever next stands in front of the array.
namespace {

template <class Gen>
void check_agree_while_reading(Gen&& next, size_t n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  Counts ref;
  ValueCounts simple;
  GridValueCounts grid;
  size_t until_read = 1;
  for (size_t i = 0; i < n; ++i) {
    const uint64_t v = next();
    ++ref[v];
    simple.add(v);
    if (i % 2) grid.add(v);  // both forms of add
    else if (!grid.add_fast(v)) grid.add_slow(v);
    if (--until_read) continue;
    until_read = 1 + rng() % 64;
    ASSERT_EQ(collect(grid), ref) << "after " << i + 1 << " samples";
    ASSERT_EQ(collect(simple), ref);
    ASSERT_EQ(grid.total(), i + 1);
    ASSERT_EQ(grid.min(), ref.begin()->first);
    ASSERT_EQ(grid.max(), ref.rbegin()->first);
  }
  EXPECT_EQ(collect(grid), ref);
  EXPECT_EQ(grid.total(), n);
}

}  // namespace

TEST(ValueCounts, CountsReadBetweenSamplesAgreeAndChangeNothing) {
  std::mt19937_64 rng(21);
  const uint64_t period = 10'000;
  // Long runs of one value on the grid (a constant II), read in between.
  uint64_t v = 0;
  size_t left = 0;
  auto runs = [&] {
    if (left == 0) {
      v = period * (1 + rng() % 6);
      left = 1 + rng() % 200;
    }
    --left;
    return v;
  };
  check_agree_while_reading(runs, 100'000, 1);
  // Two values taking turns: the run ends on every sample.
  auto alternating = [&, k = 0]() mutable { return period * (1 + (k++ & 1)); };
  check_agree_while_reading(alternating, 20'000, 2);
  // One value only: the whole stream is one run (before and after learning).
  auto one = [] { return uint64_t{7 * 10'000}; };
  check_agree_while_reading(one, 10'000, 3);
  // Runs on the grid cut by values off it and beyond the array (the
  // table, and its own shortcut for a repeated value).
  auto cut = [&] {
    const uint64_t r = rng() % 10;
    if (r == 0) return period * 3 + 1 + rng() % 5;                     // off the grid
    if (r == 1) return period * (GridValueCounts::kDenseSlots + rng() % 5);  // beyond
    return runs();
  };
  check_agree_while_reading(cut, 100'000, 4);
}

TEST(ValueCounts, RunsAcrossRelearningTheStepAgreeWhenRead) {
  // A coarse step first (40,000), with a run going when the values off it
  // refine the step to 10,000 (the array is rebuilt mid-run),
  // then runs again on the finer grid, then a value beyond every array
  // size (step 1 after a refinement below it).
  std::mt19937_64 rng(22);
  size_t i = 0;
  uint64_t v = 0;
  size_t left = 0;
  auto next = [&]() -> uint64_t {
    ++i;
    if (left == 0) {
      if (i < 5'000) v = 40'000 * (1 + rng() % 30);
      else if (i < 20'000) v = 10'000 * (1 + rng() % 300);
      else v = rng() % 3 ? 10'000 * (1 + rng() % 5) : 1 + rng() % 100'000;
      left = 1 + rng() % 50;
    }
    --left;
    return v;
  };
  check_agree_while_reading(next, 60'000, 5);
  // The smallest case: a run in the table, the learning (16 distinct
  // values), a run on the grid, values that refine the step while a run
  // of one on the grid is pending, and the first run's value again.
  uint64_t k = 0;
  auto small = [&]() -> uint64_t {
    ++k;
    if (k <= 100) return 40'000;  // before the step is learnt: the table
    if (k <= 116) return 40'000 * (k - 99);
    if (k <= 300) return 80'000;  // a run on the grid
    if (k <= 340) return 30'000 * (k - 299);  // off the grid but every 4th: refines it to 10,000
    return 80'000;
  };
  check_agree_while_reading(small, 1'000, 6);
}
