// The programmable full flag's inline case (TimedFifo::when_level_at_most)
// against the FIFO's search alone (when_level_at_most_search): both must
// give the same time before every write. A writer in bursts and a reader
// with an uneven II make the answers vary; the run must reach the inline
// case often, and the case it leaves to the search (unread count within the
// limit but a read after t), or the time test it depends on would go
// unchecked.
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "sim/pe.h"
#include "sim/run.h"
#include "tests/support/isolated.h"
#include "tests/support/lcg.h"

using namespace edflow;
using nlohmann::json;
using sim::Tick;

namespace {

constexpr Tick kCycle = 10'000;

using test::Lcg;

// Before each write asks both; pauses as the output packer does.
class Writer : public sim::Pe {
 public:
  SC_HAS_PROCESS(Writer);
  Writer(const sc_core::sc_module_name& n, const sim::ClockDomain& clk, size_t limit,
         sim::TimedFifo<uint64_t>& out)
      : Pe(n, clk), limit_(limit), out_(out) {
    SC_THREAD(run);
  }
  uint64_t said_clear = 0, wrong = 0, left_to_search = 0, paused = 0;

 private:
  void run() {
    Lcg g{3};
    Tick t = 0;
    for (uint64_t i = 0; i < 4000; ++i) {
      t += (g.next(40) == 0 ? 300 : g.next(3)) * kCycle;
      start_item_at(t);
      const Tick at = ready();
      const bool within = out_.pushed() - out_.popped() <= limit_;
      const bool clear = within && out_.last_activity() <= at;  // the inline case
      const Tick fast = out_.when_level_at_most(limit_, at);
      const Tick exact = out_.when_level_at_most_search(limit_, at);
      said_clear += clear;
      wrong += fast != exact;
      left_to_search += !clear && within;
      paused += exact > at;
      pause_until_level_at_most(out_, limit_);
      emit(out_, i, 1 + g.next(3));
      retire(1);
    }
    finish(out_);
  }
  size_t limit_;
  sim::TimedFifo<uint64_t>& out_;
};

class Reader : public sim::Pe {
 public:
  SC_HAS_PROCESS(Reader);
  Reader(const sc_core::sc_module_name& n, const sim::ClockDomain& clk, sim::TimedFifo<uint64_t>& in)
      : Pe(n, clk), in_(in) {
    SC_THREAD(run);
  }

 private:
  void run() {
    Lcg g{5};
    while (accept(in_)) retire(1 + g.next(6));
    finish();
  }
  sim::TimedFifo<uint64_t>& in_;
};

json probe(Tick quantum) {
  sim::ClockDomain clk(100.0);
  sim::TimedFifo<uint64_t> f("top.fifo", 64, kCycle, kCycle);
  Writer w("writer", clk, 40, f);
  Reader r("reader", clk, f);
  f.bind(w.local(), r.local());
  const auto outcome = sim::run_to_completion(quantum);
  return {{"deadlock", outcome.deadlock}, {"said_clear", w.said_clear}, {"wrong", w.wrong},
          {"left_to_search", w.left_to_search}, {"paused", w.paused}};
}

TEST(FifoFullFlag, InlineCaseAgreesWithTheSearch) {
  for (Tick quantum : {Tick{0}, 100 * kCycle, 10'000 * kCycle}) {
    auto res = test::run_isolated([&] { return probe(quantum); }, 120);
    ASSERT_TRUE(res.ok) << res.error;
    const json& j = res.value;
    SCOPED_TRACE(j.dump());
    ASSERT_FALSE(j["deadlock"].get<bool>());
    EXPECT_EQ(j["wrong"].get<uint64_t>(), 0u);
    EXPECT_GT(j["said_clear"].get<uint64_t>(), 100u);
    EXPECT_GT(j["left_to_search"].get<uint64_t>(), 0u);
    EXPECT_GT(j["paused"].get<uint64_t>(), 0u);
  }
}

}  // namespace
