// The time-stamped FIFO against timing known by hand.
#include <gtest/gtest.h>

#include "sim/run.h"
#include "tests/sim/test_pes.h"
#include "tests/support/isolated.h"

using namespace edflow;
using nlohmann::json;
using sim::Tick;

namespace {

constexpr Tick kCycle = 10'000;  // 100 MHz

std::vector<Tick> every(uint64_t n, uint64_t cycles) {
  std::vector<Tick> t(n);
  for (uint64_t i = 0; i < n; ++i) t[i] = i * cycles * kCycle;
  return t;
}

// Source every p cycles -> FIFO(depth) -> sink with II c; returns the sink's
// read times and the FIFO's statistics.
json source_to_sink(uint64_t n, uint64_t p, uint64_t c, size_t depth, Tick quantum,
                    bool drop = false) {
  sim::ClockDomain clk(100.0);
  sim::TimedFifo<uint64_t> f("top.fifo", depth, kCycle, kCycle);
  test::SourcePe src("src", clk, every(n, p), f, drop);
  test::SinkPe sink("sink", clk, f, c);
  f.bind(src.local(), sink.local());
  auto outcome = sim::run_to_completion(quantum);
  json j;
  j["deadlock"] = outcome.deadlock;
  j["read_times"] = json::array();
  for (auto& [i, t] : sink.got) j["read_times"].push_back({i, t});
  j["dropped"] = src.dropped;
  f.stats().to_json(j["fifo"]);
  sink.stats().to_json(j["sink"]);
  return j;
}

json run(const std::function<json()>& f) {
  auto r = test::run_isolated(f, 120);
  EXPECT_TRUE(r.ok) << r.error;
  return r.value;
}

}  // namespace

// Consumer slower than producer: the FIFO fills, the producer is
// back-pressured, and the consumer's II is exactly its own.
TEST(FifoTiming, SlowConsumerFillsFifo) {
  const uint64_t n = 1000, p = 2, c = 5;
  const size_t d = 4;
  auto j = run([&] { return source_to_sink(n, p, c, d, 0); });
  ASSERT_FALSE(j["deadlock"].get<bool>());
  // Reader: the first item is readable one cycle after it is written at 0;
  // from then on the sink is the bottleneck, one item every c cycles.
  auto& rt = j["read_times"];
  ASSERT_EQ(rt.size(), n);
  for (uint64_t i = 0; i < n; ++i) EXPECT_EQ(rt[i][1].get<Tick>(), (1 + i * c) * kCycle) << i;
  EXPECT_EQ(j["sink"]["ii"]["min"].get<double>(), c);
  EXPECT_EQ(j["sink"]["ii"]["max"].get<double>(), c);
  EXPECT_EQ(j["fifo"]["occupancy"]["max"].get<size_t>(), d);
  // Writer: item i is written when the slot of item i-d was freed, one cycle
  // after that item was read (r_{i-d} + 1 = 2 + (i-d) c cycles), and not
  // before the source, stalled by earlier waits, gets to it. Sum the waits.
  Tick blocked = 0, w_prev = 0;
  for (uint64_t i = 0; i < n; ++i) {
    const Tick want = std::max(i * p * kCycle, w_prev);
    const Tick free_at = i >= d ? (2 + (i - d) * c) * kCycle : 0;
    const Tick w = std::max(want, free_at);
    blocked += w - want;
    w_prev = w;
  }
  EXPECT_EQ(j["fifo"]["writer_blocked_time"]["value"].get<Tick>(), blocked);
}

// Consumer faster than producer: never more than one item, each in the
// FIFO exactly one cycle (its latency), so the mean fill is 1/p.
TEST(FifoTiming, FastConsumerKeepsFifoNearlyEmpty) {
  const uint64_t n = 1000, p = 5, c = 2;
  auto j = run([&] { return source_to_sink(n, p, c, 8, 0); });
  auto& rt = j["read_times"];
  ASSERT_EQ(rt.size(), n);
  for (uint64_t i = 0; i < n; ++i) EXPECT_EQ(rt[i][1].get<Tick>(), (i * p + 1) * kCycle);
  EXPECT_EQ(j["fifo"]["occupancy"]["max"].get<size_t>(), 1u);
  const double span = (n - 1) * p + 1;  // cycles from first write to last read
  EXPECT_NEAR(j["fifo"]["occupancy"]["mean"].get<double>(), n / span, 1e-9);
  EXPECT_EQ(j["fifo"]["writer_blocked_time"]["value"].get<Tick>(), 0u);
  EXPECT_EQ(j["sink"]["ii"]["mean"].get<double>(), p);
  // The sink waits p - c cycles for every item after the first, plus the
  // first item's one-cycle latency.
  EXPECT_EQ(j["sink"]["starved_time"]["value"].get<Tick>(), (1 + (n - 1) * (p - c)) * kCycle);
}

// A source that drops when full loses exactly the items a hand count says.
TEST(FifoTiming, NonBlockingWriteDropsWhenFull) {
  const uint64_t n = 100, p = 1, c = 3;
  const size_t d = 2;
  auto j = run([&] { return source_to_sink(n, p, c, d, 0, true); });
  // Simulate the FIFO by hand: slots freed one cycle after a read.
  std::vector<Tick> reads;
  std::vector<uint64_t> dropped;
  std::vector<Tick> writes;
  Tick sink_ready = 0;
  for (uint64_t i = 0; i < n; ++i) {
    const Tick t = i * p * kCycle;
    // Items written so far whose read has happened by t - 1 cycle free a slot.
    size_t in_fifo = 0;
    for (size_t k = 0; k < writes.size(); ++k)
      if (!(k < reads.size() && reads[k] + kCycle <= t)) ++in_fifo;
    if (in_fifo >= d) { dropped.push_back(i); continue; }
    writes.push_back(t);
    const Tick r = std::max(sink_ready, t + kCycle);
    reads.push_back(r);
    sink_ready = r + c * kCycle;
  }
  EXPECT_EQ(j["dropped"].get<std::vector<uint64_t>>(), dropped);
  EXPECT_EQ(j["fifo"]["rejected"]["value"].get<uint64_t>(), dropped.size());
  EXPECT_GT(dropped.size(), 50u);
}

TEST(FifoTiming, ZeroDepthIsRejectedWithItsName) {
  auto r = test::run_isolated([] {
    sim::TimedFifo<int> f("top.bad", 0, 1, 1);
    return json{};
  });
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.error.find("top.bad"), std::string::npos) << r.error;
}
