// The replay adapter's plain path (ReplayFilter::pass_plain: no crop,
// coordinate scaling, time scale or rate cap, what the platform replays by
// default) against its general per-event path, forced here by a rate cap
// that never drops or delays (a bucket of 1e18 events refilled at 1e18 per
// second): the same events out, read in spans of random sizes, and the same
// counts, over random streams with a window, a sensor size override, an
// input of unknown size and timestamps that sometimes go back before the
// window's start.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "io/replay_filter.h"

using namespace edflow;
using io::ReplayFilter;
using io::ReplayOptions;

namespace {

uint64_t next_random(uint64_t& s) {
  s += 0x9E3779B97F4A7C15ull;
  uint64_t x = s;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

class VectorReader final : public io::EventReader {
 public:
  // A size of 0: a file that does not say (nothing is outside it).
  VectorReader(const std::vector<Event>& ev, uint16_t width, uint16_t height) : ev_(ev) {
    info_.width = width;
    info_.height = height;
  }
  size_t read(std::span<Event> out) override {
    const size_t n = std::min(out.size(), ev_.size() - next_);
    std::copy_n(ev_.begin() + static_cast<long>(next_), n, out.begin());
    next_ += n;
    return n;
  }
  const io::StreamInfo& info() const override { return info_; }
  const io::ReaderCounts& counts() const override { return counts_; }

 private:
  const std::vector<Event>& ev_;
  size_t next_ = 0;
  io::StreamInfo info_;
  io::ReaderCounts counts_;
};

std::vector<Event> replay(const std::vector<Event>& in, bool sized, const ReplayOptions& o, uint64_t seed,
                          io::ReplayCounts* counts) {
  ReplayFilter f(std::make_unique<VectorReader>(in, sized ? 346 : 0, sized ? 260 : 0), o);
  std::vector<Event> out, buf(5000);
  for (;;) {
    const size_t want = 1 + next_random(seed) % buf.size();
    const size_t n = f.read(std::span<Event>(buf.data(), want));
    if (n == 0) break;
    out.insert(out.end(), buf.begin(), buf.begin() + static_cast<long>(n));
  }
  *counts = f.replay_counts();
  return out;
}

void expect_same(const io::ReplayCounts& a, const io::ReplayCounts& b, int trial) {
  EXPECT_EQ(a.read, b.read) << trial;
  EXPECT_EQ(a.passed, b.passed) << trial;
  EXPECT_EQ(a.before_window, b.before_window) << trial;
  EXPECT_EQ(a.outside_crop, b.outside_crop) << trial;
  EXPECT_EQ(a.outside_sensor, b.outside_sensor) << trial;
  EXPECT_EQ(a.rate_dropped, b.rate_dropped) << trial;
  EXPECT_EQ(a.rate_delayed, b.rate_delayed) << trial;
  EXPECT_EQ(a.reached_window_end, b.reached_window_end) << trial;
}

TEST(ReplayPlainPath, EqualsTheGeneralPath) {
  uint64_t seed = 7;
  for (int trial = 0; trial < 40; ++trial) {
    // Up to ~3 of the filter's 65536-event batches (with a window's end; ~50 of 4096 without).
    const size_t n = trial % 4 == 0 ? 150000 + next_random(seed) % 60000 : next_random(seed) % 3000;
    std::vector<Event> in(n);
    const bool sized = trial % 7 != 3;  // else any coordinate up to 65535
    int64_t t = static_cast<int64_t>(next_random(seed) % 1000);
    const int64_t start = t;
    for (auto& e : in) {
      const uint64_t r = next_random(seed);
      t += static_cast<int64_t>(r % 4);
      e.t_us = r % 97 == 0 ? t - static_cast<int64_t>(r % 50) : t;  // a few go back
      // and a few far back, to around the window's start, also after the
      // first batch
      if (r % 389 == 0) e.t_us = start + static_cast<int64_t>((r >> 32) % 300);
      e.x = static_cast<uint16_t>(sized ? (r >> 8) % 400 : r >> 8);
      e.y = static_cast<uint16_t>(sized ? (r >> 20) % 300 : r >> 24);
      e.p = static_cast<uint8_t>((r >> 40) & 1);
    }
    ReplayOptions plain;
    if (trial % 3) plain.from_us = static_cast<int64_t>(next_random(seed) % 200);
    if (trial % 2) plain.to_us = plain.from_us + 1 + static_cast<int64_t>(next_random(seed) % (2 * n + 10));
    if (trial % 5 == 1) plain.width = static_cast<uint16_t>(200 + next_random(seed) % 200);
    if (trial % 5 == 2) plain.height = static_cast<uint16_t>(150 + next_random(seed) % 150);
    ReplayOptions general = plain;
    general.rate_cap_eps = 1e18;
    general.burst_events = 1e18;
    io::ReplayCounts got, want;
    const uint64_t spans = next_random(seed);
    const auto a = replay(in, sized, plain, spans, &got);
    const auto b = replay(in, sized, general, spans, &want);
    ASSERT_EQ(a, b) << "trial " << trial;
    expect_same(got, want, trial);
  }
}

}  // namespace
