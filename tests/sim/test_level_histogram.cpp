// A FIFO's occupancy (sim/stats.h LevelHistogram): the total time and the
// highest level held are read from the times per level when reported, and
// equal what keeping them up to date on every add() gave (the simple
// definition, kept here).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "sim/stats.h"

using namespace edflow::sim;

TEST(LevelHistogram, TotalAndHighestLevelComeFromTheTimesPerLevel) {
  std::mt19937_64 rng(7);
  for (int run = 0; run < 50; ++run) {
    const size_t depth = 1 + rng() % 20;
    LevelHistogram h(depth, 1e6);
    Tick total = 0;
    size_t max_seen = 0;
    const int adds = static_cast<int>(rng() % 40);
    for (int i = 0; i < adds; ++i) {
      const size_t level = rng() % (depth + 1);
      const Tick d = rng() % 3 ? rng() % 1'000'000 : 0;  // a level left at once holds no time
      h.add(level, d);
      total += d;
      if (d && level > max_seen) max_seen = level;
      if (rng() % 10 == 0) {
        const size_t noted = rng() % (depth + 1);
        h.note_level(noted);
        max_seen = std::max(max_seen, noted);
      }
    }
    EXPECT_EQ(h.total_time(), total);
    EXPECT_EQ(h.max_seen(), max_seen);
  }
}
