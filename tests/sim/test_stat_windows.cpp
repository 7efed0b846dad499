// Counters bucketed per window of simulated time (sim/stat_windows.h): each
// increment goes to the window of the time its owner says the action
// happened at, whatever order the increments come in; only named counters
// with a time are bucketed; the memory bound is reported, not silent.
#include <gtest/gtest.h>

#include "sim/stats.h"

using namespace edflow::sim;

namespace {

using Buckets = std::vector<std::pair<uint64_t, uint64_t>>;

struct WindowsOn {
  explicit WindowsOn(WindowSpec s) { StatRegistry::instance().enable_windows(std::move(s)); }
  ~WindowsOn() { StatRegistry::instance().disable_windows(); }
};

}  // namespace

TEST(StatWindows, IncrementsGoToTheWindowOfTheirActionTime) {
  WindowsOn on({10 * kPsPerUs, {"pushes", "pops"}});
  Tick when = 0;
  StatGroup g("test.windows.a", &when);
  Counter& pushes = g.counter("pushes", "items", "");
  Counter& other = g.counter("rejected", "items", "");  // not named: not bucketed
  when = 3 * kPsPerUs;
  ++pushes;
  when = 9 * kPsPerUs + 999'999;  // still window 0
  pushes += 2;
  when = 25 * kPsPerUs;  // window 2; window 1 stays absent
  pushes += 4;
  when = 12 * kPsPerUs;  // a late action in an earlier window is inserted in order
  ++pushes;
  ++other;
  EXPECT_EQ(pushes.value(), 8u);
  ASSERT_NE(pushes.windows(), nullptr);
  EXPECT_EQ(pushes.windows()->buckets(), (Buckets{{0, 3}, {1, 1}, {2, 4}}));
  EXPECT_EQ(other.windows(), nullptr);

  const WindowedStats w = StatRegistry::instance().windowed();
  EXPECT_EQ(w.length, 10 * kPsPerUs);
  EXPECT_FALSE(w.overflow);
  ASSERT_EQ(w.groups.size(), 1u);
  EXPECT_EQ(w.groups[0].path, "test.windows.a");
  ASSERT_EQ(w.groups[0].counters.size(), 1u);
  EXPECT_EQ(w.groups[0].counters[0].name, "pushes");
}

TEST(StatWindows, PerCounterTimeOverridesTheGroupsAndNoTimeMeansNoBuckets) {
  WindowsOn on({kPsPerUs, {"pushes", "pops"}});
  Tick write = 0, read = 0;
  StatGroup fifo("test.windows.fifo");  // no group time
  Counter& pushes = fifo.counter("pushes", "items", "", &write);
  Counter& pops = fifo.counter("pops", "items", "", &read);
  StatGroup untimed("test.windows.untimed");
  Counter& u = untimed.counter("pushes", "items", "");
  write = 1 * kPsPerUs, read = 5 * kPsPerUs;
  ++pushes, ++pops, ++u;
  EXPECT_EQ(pushes.windows()->buckets(), (Buckets{{1, 1}}));
  EXPECT_EQ(pops.windows()->buckets(), (Buckets{{5, 1}}));
  EXPECT_EQ(u.windows(), nullptr);
}

TEST(StatWindows, OffByDefaultAndBoundedWhenOn) {
  Tick when = 0;
  {
    StatGroup g("test.windows.off", &when);
    EXPECT_EQ(g.counter("pushes", "items", "").windows(), nullptr);
  }
  WindowSpec spec{kPsPerUs, {"pushes"}};
  spec.max_windows = 4;
  WindowsOn on(spec);
  StatGroup g("test.windows.bounded", &when);
  Counter& c = g.counter("pushes", "items", "");
  when = 3 * kPsPerUs;
  ++c;
  EXPECT_FALSE(StatRegistry::instance().windowed().overflow);
  when = 4 * kPsPerUs;  // window 4 of 4 allowed (0..3)
  ++c;
  EXPECT_EQ(c.value(), 2u);  // the total still counts it
  EXPECT_TRUE(StatRegistry::instance().windowed().overflow);
}
