// Pe::accept_run (TimedFifo::take_written_run) against its simple form, an
// accept() and retire_after() per item: the same statistics and the same
// local time, whatever the bursts, gaps, FIFO latency, depth and quantum.
#include <gtest/gtest.h>

#include "sim/run.h"
#include "tests/sim/test_pes.h"
#include "tests/support/isolated.h"

using namespace edflow;
using nlohmann::json;
using sim::Tick;

namespace {

constexpr Tick kCycle = 10'000;  // 100 MHz

// Drains its input in packets as the USB bulk link does: a packet goes on
// while the next item is written by the time it could be read, up to
// `max` items, then costs `gap`. With `run` the items after a packet's
// first are taken by accept_run.
class PacketSinkPe : public sim::Pe {
 public:
  SC_HAS_PROCESS(PacketSinkPe);
  PacketSinkPe(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
               sim::TimedFifo<uint64_t>& in, Tick ii, size_t max, Tick gap, bool run)
      : Pe(n, clk), in_(in), ii_(ii), max_(max), gap_(gap), run_(run), buf_(max) {
    SC_THREAD(body);
  }
  std::vector<uint64_t> got;
  std::vector<Tick> packet_ends;
  uint64_t runs = 0;  // accept_run calls that took items

 private:
  void body() {
    size_t n = 0;
    for (;;) {
      // With `run` a packet's first item too (any_first), as the link.
      const size_t k = run_ ? accept_run(in_, buf_.data() + n, max_ - n, ii_, n == 0) : 0;
      if (k) {
        n += k;
        ++runs;
      } else {
        auto x = accept(in_);
        if (!x) break;
        buf_[n++] = *x;
        retire_after(ii_);
      }
      if (n >= max_ || in_.empty_at_reader(ready())) {
        got.insert(got.end(), buf_.begin(), buf_.begin() + static_cast<ptrdiff_t>(n));
        packet_ends.push_back(ready());
        local().advance_to(ready() + gap_);
        n = 0;
      }
    }
    got.insert(got.end(), buf_.begin(), buf_.begin() + static_cast<ptrdiff_t>(n));
    finish();
  }
  sim::TimedFifo<uint64_t>& in_;
  Tick ii_;
  size_t max_;
  Tick gap_;
  bool run_;
  std::vector<uint64_t> buf_;
};

// Bursts of `burst` items one cycle apart, `pause` cycles between bursts.
std::vector<Tick> bursts(uint64_t n, uint64_t burst, uint64_t pause) {
  std::vector<Tick> t(n);
  Tick at = 0;
  for (uint64_t i = 0; i < n; ++i) {
    t[i] = at;
    at += (i % burst == burst - 1 ? pause : 1) * kCycle;
  }
  return t;
}

struct Case {
  uint64_t n, burst, pause;
  size_t depth;
  Tick latency;
  Tick ii;
  size_t max;
  Tick quantum;
};

json drain(const Case& c, bool run) {
  sim::ClockDomain clk(100.0);
  sim::TimedFifo<uint64_t> f("top.fifo", c.depth, c.latency, kCycle);
  test::SourcePe src("src", clk, bursts(c.n, c.burst, c.pause), f);
  PacketSinkPe sink("sink", clk, f, c.ii, c.max, 3 * kCycle, run);
  f.bind(src.local(), sink.local());
  auto outcome = sim::run_to_completion(c.quantum);
  json j;
  j["deadlock"] = outcome.deadlock;
  j["got"] = sink.got;
  j["packet_ends"] = sink.packet_ends;
  f.stats().to_json(j["fifo"]);
  sink.stats().to_json(j["sink"]);
  src.stats().to_json(j["src"]);
  if (run) j["runs"] = sink.runs;
  return j;
}

json isolated(const std::function<json()>& f) {
  auto r = test::run_isolated(f, 120);
  EXPECT_TRUE(r.ok) << r.error;
  return r.value;
}

}  // namespace

TEST(AcceptRun, SameAsItemByItem) {
  const Case cases[] = {
      {3000, 7, 40, 16, kCycle, 2 * kCycle, 512, 0},
      {3000, 7, 40, 16, kCycle, 2 * kCycle, 5, 100 * kCycle},
      {5000, 300, 900, 200, 0, 3 * kCycle, 64, 1000 * kCycle},
      {5000, 50, 10, 4096, 5 * kCycle, kCycle / 2, 512, 10'000 * kCycle},
      {2000, 1, 3, 8, 2 * kCycle, 4 * kCycle, 3, 37 * kCycle},
      {4000, 1000, 5000, 1024, kCycle, 7 * kCycle / 3, 100, 0},
      // Items further apart than the II: one-item packets, the next one
      // not written yet when it could go.
      {3000, 1, 10, 4096, kCycle, kCycle, 64, 500 * kCycle},
      {3000, 2, 12, 4096, 0, kCycle, 64, 500 * kCycle},
  };
  for (const Case& c : cases) {
    const json simple = isolated([&] { return drain(c, false); });
    json fast = isolated([&] { return drain(c, true); });
    ASSERT_FALSE(simple["deadlock"].get<bool>());
    EXPECT_EQ(simple["got"].size(), c.n);
    // The runs were taken, not only single items by accept() (with quantum
    // 0 every item is at a sync point: accept() takes them all).
    if (c.quantum > 0) {
      EXPECT_GT(fast["runs"].get<uint64_t>(), 50u) << "case n=" << c.n;
    }
    fast.erase("runs");
    EXPECT_EQ(fast, simple) << "case n=" << c.n << " burst=" << c.burst << " max=" << c.max;
  }
}
