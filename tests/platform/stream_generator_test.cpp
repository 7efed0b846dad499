// `--generate`'s streams (StreamGenerator) against their simple form: the
// generated events against make()'s formulas written out here with
// std::mt19937_64 and `%` (the Random pattern's fast path divides by the
// DAVIS346's size as constants), read in spans of varying sizes, so that
// spans and the end of the stream fall anywhere.
#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "platforms/davis346zynq/sensor/stream_generator.h"

using namespace edflow;
using davis::StreamGenerator;

namespace {

// Every event of a spec, read `span`, `span + 1`, ... events at a time.
std::vector<Event> generate(const std::string& spec, size_t span) {
  StreamGenerator g(spec);
  std::vector<Event> all, buf(span + 64);
  for (;;) {
    const size_t n = g.read(std::span<Event>(buf.data(), span));
    if (n == 0) break;
    all.insert(all.end(), buf.begin(), buf.begin() + static_cast<long>(n));
    span = span % 63 + 1;
  }
  EXPECT_EQ(g.counts().events, all.size());
  return all;
}

// The Random pattern as make() defines it.
std::vector<Event> simple_random(uint64_t events, double rate_meps, uint64_t seed, uint64_t w, uint64_t h) {
  std::mt19937_64 rng(seed);
  std::vector<Event> v;
  for (uint64_t i = 0; i < events; ++i) {
    Event e;
    e.t_us = static_cast<int64_t>(static_cast<double>(i) * 1e6 / (rate_meps * 1e6));
    e.x = static_cast<uint16_t>(rng() % w);
    e.y = static_cast<uint16_t>(rng() % h);
    e.p = static_cast<uint8_t>(i & 1);
    v.push_back(e);
  }
  return v;
}

TEST(StreamGenerator, RandomIsMakesFormulaAtTheDefaultSize) {
  const auto want = simple_random(5000, 20, 7, 346, 260);
  EXPECT_EQ(generate("random:rate_meps=20,events=5000,seed=7", 1), want);
  EXPECT_EQ(generate("random:rate_meps=20,events=5000,seed=7", 4096), want);
  EXPECT_EQ(generate("random:rate_meps=0.3,events=3000", 50), simple_random(3000, 0.3, 1, 346, 260));
}

TEST(StreamGenerator, RandomIsMakesFormulaAtOtherSizes) {
  EXPECT_EQ(generate("random:rate_meps=3,events=4000,seed=11,width=1280,height=720", 7),
            simple_random(4000, 3, 11, 1280, 720));
  EXPECT_EQ(generate("random:rate_meps=3,events=2000,seed=2,width=346,height=200", 7),
            simple_random(2000, 3, 2, 346, 200));
  EXPECT_EQ(generate("random:rate_meps=3,events=2000,seed=2,width=1,height=1", 9),
            simple_random(2000, 3, 2, 1, 1));
}

TEST(StreamGenerator, RowPatternsAreUnchanged) {
  const auto rows = generate("rows:rate_meps=8,events=1000", 13);
  ASSERT_EQ(rows.size(), 1000u);
  for (uint64_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].t_us, static_cast<int64_t>(static_cast<double>(i) * 1e6 / 8e6));
    EXPECT_EQ(rows[i].x, (i * 7) % 346);
    EXPECT_EQ(rows[i].y, i % 260);
    EXPECT_EQ(rows[i].p, i & 1);
  }
  const auto row = generate("row:rate_meps=8,events=1000", 13);
  ASSERT_EQ(row.size(), 1000u);
  for (uint64_t i = 0; i < row.size(); ++i) {
    EXPECT_EQ(row[i].x, i % 346);
    EXPECT_EQ(row[i].y, (static_cast<uint64_t>(row[i].t_us) * 13) % 260);
  }
}

}  // namespace
