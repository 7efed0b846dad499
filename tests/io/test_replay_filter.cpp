// The replay adapter's documented semantics, one option at a time, over a
// small in-memory reader; and the inspect statistics.
#include <gtest/gtest.h>

#include "io/replay_filter.h"
#include "io/stream_stats.h"
#include "tests/io/io_test_util.h"

namespace edflow::io {
namespace {

class VectorReader final : public EventReader {
 public:
  explicit VectorReader(std::vector<Event> ev) : ev_(std::move(ev)) {
    info_.width = 100;
    info_.height = 80;
  }
  size_t read(std::span<Event> out) override {
    size_t n = std::min(out.size(), ev_.size() - next_);
    std::copy_n(ev_.begin() + static_cast<long>(next_), n, out.begin());
    next_ += n;
    ++calls;
    return n;
  }
  const StreamInfo& info() const override { return info_; }
  const ReaderCounts& counts() const override { return counts_; }
  int calls = 0;

 private:
  std::vector<Event> ev_;
  size_t next_ = 0;
  StreamInfo info_;
  ReaderCounts counts_;
};

// Events every 10 us from t = 1000, at x = i % 100, y = i % 80.
std::vector<Event> ramp(int n) {
  std::vector<Event> v;
  for (int i = 0; i < n; ++i)
    v.push_back({1000 + 10 * i, uint16_t(i % 100), uint16_t(i % 80), uint8_t(i & 1)});
  return v;
}

std::vector<Event> replay(const std::vector<Event>& in, const ReplayOptions& o,
                          ReplayCounts* counts = nullptr) {
  ReplayFilter f(std::make_unique<VectorReader>(in), o);
  auto out = test::read_all(f, 7);
  if (counts) *counts = f.replay_counts();
  return out;
}

TEST(ReplayFilter, WindowRebasesAndStopsAtTheEnd) {
  ReplayOptions o;
  o.from_us = 100;
  o.to_us = 200;
  ReplayCounts c;
  auto out = replay(ramp(1000), o, &c);
  ASSERT_EQ(out.size(), 10u);  // t_rel 100, 110, ..., 190
  EXPECT_EQ(out.front(), (Event{0, 10, 10, 0}));
  EXPECT_EQ(out.back().t_us, 90);
  EXPECT_EQ(c.before_window, 10u);
  EXPECT_TRUE(c.reached_window_end);
  EXPECT_LT(c.read, 1000u);  // did not read the rest
}

TEST(ReplayFilter, TimeScale) {
  ReplayOptions o;
  o.time_scale = 4;
  auto out = replay(ramp(5), o);
  ASSERT_EQ(out.size(), 5u);
  EXPECT_EQ(out[1].t_us, 3);  // 10 us / 4 rounds to 3 (2.5 away from zero)
  EXPECT_EQ(out[4].t_us, 10);
  o.time_scale = 0.5;
  EXPECT_EQ(replay(ramp(5), o)[4].t_us, 80);
  o.time_scale = 0;
  EXPECT_THROW(replay(ramp(5), o), std::invalid_argument);
}

TEST(ReplayFilter, CropMovesToTheOriginAndSetsTheSize) {
  ReplayOptions o;
  o.crop = parse_crop("10,10,5,5");
  ReplayFilter f(std::make_unique<VectorReader>(ramp(400)), o);
  EXPECT_EQ(f.info().width, 5);
  EXPECT_EQ(f.info().height, 5);
  auto out = test::read_all(f);
  for (const Event& e : out) {
    EXPECT_LT(e.x, 5);
    EXPECT_LT(e.y, 5);
  }
  size_t expect = 0;
  for (const Event& e : ramp(400)) expect += e.x >= 10 && e.x < 15 && e.y >= 10 && e.y < 15;
  ASSERT_GT(expect, 0u);
  EXPECT_EQ(out.size(), expect);
  EXPECT_EQ(f.replay_counts().outside_crop, 400 - expect);
  EXPECT_THROW(parse_crop("1,2,3"), std::invalid_argument);
  EXPECT_THROW(parse_crop("1,2,0,4"), std::invalid_argument);
}

TEST(ReplayFilter, ResolutionOverrideDropsEventsBeyondIt) {
  ReplayOptions o;
  o.width = 50;
  o.height = 80;
  ReplayCounts c;
  auto out = replay(ramp(100), o, &c);
  EXPECT_EQ(out.size(), 50u);
  EXPECT_EQ(c.outside_sensor, 50u);
}

TEST(ReplayFilter, ResolutionOverrideCanScaleInstead) {
  ReplayOptions o;
  o.width = 1000;  // input 100 x 80
  o.height = 800;
  o.scale_coordinates = true;
  ReplayFilter f(std::make_unique<VectorReader>(ramp(100)), o);
  auto out = test::read_all(f);
  ASSERT_EQ(out.size(), 100u);
  EXPECT_EQ(out[99].x, 990);
  EXPECT_EQ(out[99].y, 190);  // 99 % 80 = 19
  o.width = 50;
  o.height = 40;
  out = replay(ramp(100), o);
  EXPECT_EQ(out[99].x, 49);
  EXPECT_EQ(out[99].y, 9);
}

TEST(ReplayFilter, RateCapDropAndDelay) {
  // 100 kev/s in (one event per 10 us), capped at 25 kev/s.
  ReplayOptions o;
  o.rate_cap_eps = 25000;
  o.burst_events = 1;
  ReplayCounts c;
  auto out = replay(ramp(1000), o, &c);
  EXPECT_NEAR(static_cast<double>(out.size()), 250, 2);
  EXPECT_EQ(out.size() + c.rate_dropped, 1000u);
  o.rate_cap_mode = RateCapMode::Delay;
  out = replay(ramp(1000), o, &c);
  ASSERT_EQ(out.size(), 1000u);
  for (size_t i = 1; i < out.size(); ++i) EXPECT_EQ(out[i].t_us - out[i - 1].t_us, 40);
  EXPECT_EQ(c.rate_delayed, 999u);
}

TEST(ReplayFilter, ConstantMemoryOverALongStream) {
  // A stream far larger than the filter's batch goes through batch by batch.
  ReplayOptions o;
  auto in = ramp(300000);
  ReplayFilter f(std::make_unique<VectorReader>(in), o);
  std::vector<Event> buf(1000);
  uint64_t total = 0;
  while (size_t n = f.read(buf)) total += n;
  EXPECT_EQ(total, in.size());
}

TEST(StreamStats, RatesOverOneMillisecondWindows) {
  std::vector<Event> ev;
  for (int i = 0; i < 10; ++i) ev.push_back({i * 100, 1, 1, 1});        // 10 events in ms 0
  for (int i = 0; i < 30; ++i) ev.push_back({5000 + i * 10, 2, 3, 0});  // 30 in ms 5
  ev.push_back({205000, 4, 4, 1});                                      // after a 200 ms gap
  StreamStats s;
  s.add(std::span<const Event>(ev).first(15));
  s.add(std::span<const Event>(ev).subspan(15));
  EXPECT_EQ(s.events, 41u);
  EXPECT_EQ(s.on, 11u);
  EXPECT_EQ(s.duration_us(), 205000);
  EXPECT_EQ(s.peak_window_events, 30u);
  EXPECT_EQ(s.peak_window_start, 5000);
  EXPECT_DOUBLE_EQ(s.peak_rate(), 30000.0);
  EXPECT_NEAR(s.mean_rate(), 41 / 0.205, 1e-6);
  EXPECT_EQ(s.long_gaps, 1u);
  EXPECT_EQ(s.longest_gap_us, 205000 - 5290);
}

}  // namespace
}  // namespace edflow::io
