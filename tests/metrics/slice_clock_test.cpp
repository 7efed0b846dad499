// Slice times from rotation events, and the flow they give on the golden
// as-built ABMOF output of the synthetic square (+100, +50) px/s.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "metrics/slice_clock.h"

namespace edflow::metrics {
namespace {

TEST(SliceClock, IntervalIsBetweenTheMeansOfTheTwoPreviousSlices) {
  SliceClock c;
  c.on_event(0, false);
  c.on_event(10, false);  // slice 0: 0..10, mean 5
  EXPECT_FALSE(c.match_interval_s());
  auto closed = c.on_event(20, true);  // starts slice 1 with this event
  ASSERT_TRUE(closed);
  EXPECT_EQ(closed->events, 2u);
  EXPECT_DOUBLE_EQ(closed->time_us(), 5);
  EXPECT_FALSE(c.match_interval_s());  // only one complete slice
  c.on_event(40, false);               // slice 1: 20..40, mean 30
  c.on_event(50, true);                // slice 2 starts
  ASSERT_TRUE(c.match_interval_s());
  EXPECT_DOUBLE_EQ(*c.match_interval_s(), 25e-6);
  c.on_event(130, true);  // slice 2 is one event: mean 50; interval 50 - 30
  EXPECT_DOUBLE_EQ(*c.match_interval_s(), 20e-6);
  EXPECT_EQ(c.slices_closed(), 3u);
}

TEST(AbmofWord, DecodesTheElevenBitWord) {
  EXPECT_TRUE(decode_abmof_word(2046).rotation);
  EXPECT_FALSE(decode_abmof_word(2047).valid);
  const AbmofWord w = decode_abmof_word((-4 + 21) * 43 + (-2 + 21));
  EXPECT_TRUE(w.valid);
  EXPECT_EQ(w.ofx, -4);
  EXPECT_EQ(w.ofy, -2);
  EXPECT_EQ(decode_abmof_word(0).ofx, -21);
  EXPECT_EQ(decode_abmof_word(0xF800 | 2047).valid, false);  // bits 16..11 ignored
}

std::vector<std::vector<std::string>> read_csv_gz(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) return {};
  std::vector<std::vector<std::string>> rows;
  char buf[512];
  while (gzgets(f, buf, sizeof buf)) {
    std::vector<std::string> row;
    std::stringstream ss(buf);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(cell);
    rows.push_back(row);
  }
  gzclose(f);
  return rows;
}

// The vectors point from the current slice back to the older one (golden
// README), so velocity = -(ofx, ofy) / interval. The square moves in 10 ms
// jumps and the vector is quantised to 4 px per ~38 ms interval, hence 10 %.
TEST(SliceClock, GoldenSyntheticSquareGivesItsVelocity) {
  const std::string dir = std::string(EDFLOW_SHARED_DIR) + "/golden/";
  auto ev = read_csv_gz(dir + "synthetic_square.events.csv.gz");
  auto hls = read_csv_gz(dir + "synthetic_square.hls.csv.gz");
  if (ev.empty() || hls.empty()) GTEST_SKIP() << "golden files not found in " << dir;
  ASSERT_EQ(ev.size(), hls.size());
  SliceClock c;
  double sx = 0, sy = 0;
  int n = 0;
  for (size_t i = 1; i < ev.size(); ++i) {
    const AbmofWord w = decode_abmof_word(static_cast<uint32_t>(std::stoul(hls[i][2])));
    c.on_event(std::stoll(ev[i][1]), w.rotation);
    if (!w.valid) continue;
    auto dt = c.match_interval_s();
    ASSERT_TRUE(dt) << "a vector before two complete slices, event " << i;
    sx += -w.ofx / *dt, sy += -w.ofy / *dt, ++n;
  }
  EXPECT_EQ(n, 4426);             // golden README: valid vectors
  EXPECT_EQ(c.slices_closed(), 11u);  // rotations
  EXPECT_NEAR(sx / n, 100, 10);
  EXPECT_NEAR(sy / n, 50, 5);
}

}  // namespace
}  // namespace edflow::metrics
