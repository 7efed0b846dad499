// A PE's and a FIFO's counters with windows (sim/stat_windows.h) on:
// Counter::add, which both use per item, takes the counters' own path
// then, so each increment lands in the window of its action's time, and
// the totals are those of the same run without windows (plain adds).
#include <gtest/gtest.h>

#include <map>

#include "sim/run.h"
#include "sim/stats.h"
#include "tests/sim/test_pes.h"
#include "tests/support/isolated.h"

using namespace edflow;
using nlohmann::json;
using sim::Tick;

namespace {

constexpr Tick kCycle = 10'000;
constexpr Tick kWindow = 50 * kCycle;
const char* const kCounters[] = {"items_in", "items_out", "busy_time", "starved_time",
                                 "backpressure_time"};
// A FIFO's counters with a time of their own (its blocked and starved
// times have none, so no windows).
const char* const kFifoCounters[] = {"pushes", "pops"};

// source (bursty) -> stage (II 1-4, latency 2-10) -> shallow FIFO -> sink
// with II 3 (so the stage is back-pressured and the sink starved at times).
json pipeline(bool windows) {
  if (windows) {
    sim::WindowSpec spec{kWindow, {}};
    for (const char* n : kCounters) spec.names.insert(n);
    for (const char* n : kFifoCounters) spec.names.insert(n);
    sim::StatRegistry::instance().enable_windows(spec);
  }
  sim::ClockDomain clk(100.0);
  std::vector<Tick> times;
  Tick t = 0;
  for (uint64_t i = 0; i < 3000; ++i) {
    t += (i % 11 == 0 ? 60 : i % 3) * kCycle;
    times.push_back(t);
  }
  sim::TimedFifo<uint64_t> f0("top.f0", 8, kCycle, kCycle), f1("top.f1", 2, kCycle, kCycle);
  test::SourcePe src("src", clk, times, f0);
  test::StagePe stage("stage", clk, f0, f1, [](uint64_t x) { return 1 + x % 4; },
                      [](uint64_t x) { return 2 + x % 9; });
  test::SinkPe sink("sink", clk, f1, 3);
  f0.bind(src.local(), stage.local());
  f1.bind(stage.local(), sink.local());
  sim::run_to_completion(kCycle * 100);
  json j;
  j["stats"] = sim::StatRegistry::instance().to_json();
  j["sink_accepts"] = json::array();
  for (auto& [item, at] : sink.got) j["sink_accepts"].push_back(at);
  j["windows"] = json::object();
  for (auto& g : sim::StatRegistry::instance().windowed().groups)
    for (auto& c : g.counters) j["windows"][g.path][c.name] = c.buckets;
  return j;
}

json run(bool windows) {
  auto r = test::run_isolated([=] { return pipeline(windows); }, 120);
  EXPECT_TRUE(r.ok) << r.error;
  return r.value;
}

}  // namespace

TEST(PeWindows, CountsPerWindowAreExactAndTotalsUnchanged) {
  const json plain = run(false), windowed = run(true);
  ASSERT_FALSE(plain.is_null());
  ASSERT_FALSE(windowed.is_null());
  EXPECT_EQ(plain["stats"], windowed["stats"]);
  EXPECT_TRUE(plain["windows"].empty());
  // Every bucketed counter of every PE adds up to its total.
  for (const char* pe : {"src", "stage", "sink"})
    for (const char* n : kCounters) {
      uint64_t sum = 0;
      for (auto& b : windowed["windows"][pe][n]) sum += b[1].get<uint64_t>();
      EXPECT_EQ(sum, windowed["stats"][pe][n]["value"].get<uint64_t>()) << pe << "." << n;
    }
  for (const char* fifo : {"top.f0", "top.f1"})
    for (const char* n : kFifoCounters) {
      uint64_t sum = 0;
      for (auto& b : windowed["windows"][fifo][n]) sum += b[1].get<uint64_t>();
      EXPECT_EQ(sum, windowed["stats"][fifo][n]["value"].get<uint64_t>()) << fifo << "." << n;
    }
  // The sink's items_in per window of its accept times, counted here; its
  // input FIFO's reads are those accepts.
  std::map<uint64_t, uint64_t> expect;
  for (auto& at : windowed["sink_accepts"]) ++expect[at.get<Tick>() / kWindow];
  std::map<uint64_t, uint64_t> got;
  for (auto& b : windowed["windows"]["sink"]["items_in"]) got[b[0]] = b[1];
  EXPECT_EQ(got, expect);
  EXPECT_GT(got.size(), 10u);
  std::map<uint64_t, uint64_t> pops;
  for (auto& b : windowed["windows"]["top.f1"]["pops"]) pops[b[0]] = b[1];
  EXPECT_EQ(pops, expect);
}
