// Temporal decoupling must not change the timing: the same pipeline run
// with quantum zero and with large quanta gives identical statistics and
// identical per-item times; so must deferring FIFO wake-ups
// (sim/deferred_wakes.h) against waking on every item. Also: a deadlocked pipeline is reported, named,
// and never hangs.
#include <gtest/gtest.h>

#include "sim/run.h"
#include "sim/stats.h"
#include "tests/sim/test_pes.h"
#include "tests/support/isolated.h"
#include "tests/support/same_run.h"

using namespace edflow;
using nlohmann::json;
using sim::Tick;

namespace {

constexpr Tick kCycle = 10'000;

uint64_t mix(uint64_t x) {  // a fixed pseudo-random function of the item
  x ^= x >> 33; x *= 0xff51afd7ed558ccdULL; x ^= x >> 33;
  return x;
}

// source (bursty, drops when full) -> stage A -> stage B -> sink that samples
// its input level before each read (the ABMOF skip rule needs that).
json pipeline(Tick quantum, bool deferred_wakes = true) {
  sim::DeferredWakes::set_enabled(deferred_wakes);
  sim::ClockDomain clk(100.0);
  std::vector<Tick> times;
  Tick t = 0;
  for (uint64_t i = 0; i < 20000; ++i) {
    t += (mix(i) % 7 == 0 ? 40 : mix(i) % 3) * kCycle;
    times.push_back(t);
  }
  sim::TimedFifo<uint64_t> f0("top.f0", 16, kCycle, kCycle), f1("top.f1", 3, kCycle, kCycle),
      f2("top.f2", 5, 2 * kCycle, kCycle);
  test::SourcePe src("src", clk, times, f0, true);
  test::StagePe a("a", clk, f0, f1, [](uint64_t x) { return 1 + mix(x) % 4; },
                  [](uint64_t x) { return 2 + mix(x + 1) % 9; });
  test::StagePe b("b", clk, f1, f2, [](uint64_t x) { return 1 + mix(x + 2) % 5; },
                  [](uint64_t) { return 3; });
  test::SinkPe sink("sink", clk, f2, 2, true);
  f0.bind(src.local(), a.local());
  f1.bind(a.local(), b.local());
  f2.bind(b.local(), sink.local());
  auto out = sim::run_to_completion(quantum);
  json j;
  j["deadlock"] = out.deadlock;
  j["end"] = out.end_time;
  j["stats"] = sim::StatRegistry::instance().to_json();
  j["got"] = sink.got;
  j["levels"] = sink.levels;
  j["dropped"] = src.dropped;
  return j;
}

json run(Tick quantum, bool deferred_wakes = true) {
  auto r = test::run_isolated([=] { return pipeline(quantum, deferred_wakes); }, 120);
  EXPECT_TRUE(r.ok) << r.error;
  return r.value;
}

}  // namespace

TEST(Decoupling, DeferredWakesGiveTheSameResultsAsWakingOnEveryItem) {
  for (Tick q : {Tick{0}, Tick{100} * kCycle, Tick{1'000'000'000'000}}) {
    const json simple = run(q, false), batched = run(q, true);
    ASSERT_FALSE(simple["deadlock"].get<bool>());
    EXPECT_FALSE(batched["deadlock"].get<bool>()) << "quantum " << q;
    test::expect_same_run(simple, batched, {"got", "levels", "dropped"}, "quantum " + std::to_string(q));
  }
}

TEST(Decoupling, LargeQuantaGiveIdenticalStatistics) {
  const json ref = run(0);
  ASSERT_FALSE(ref["deadlock"].get<bool>());
  ASSERT_GT(ref["dropped"].size(), 0u) << "the scenario should exercise drops";
  ASSERT_GT(ref["got"].size(), 10000u);
  for (Tick q : {Tick{100} * kCycle, Tick{1'000'000'000}, Tick{1'000'000'000'000}}) {
    const json j = run(q);
    test::expect_same_run(ref, j, {"got", "levels", "dropped"}, "quantum " + std::to_string(q));
  }
}

namespace {

// Writes k items to a, then one to b, per input; the reader takes b first,
// then k from a. With a shallower than k this deadlocks, as the hardware would.
class ForkPe : public sim::Pe {
 public:
  SC_HAS_PROCESS(ForkPe);
  ForkPe(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
         sim::TimedFifo<uint64_t>& in, sim::TimedFifo<uint64_t>& a, sim::TimedFifo<uint64_t>& b)
      : Pe(n, clk), in_(in), a_(a), b_(b) { SC_THREAD(run); }
 private:
  void run() {
    while (auto x = accept(in_)) {
      for (int k = 0; k < 4; ++k) emit(a_, *x, 1);
      emit(b_, *x, 1);
      retire(1);
    }
    finish(a_, b_);
  }
  sim::TimedFifo<uint64_t>&in_, &a_, &b_;
};

class JoinPe : public sim::Pe {
 public:
  SC_HAS_PROCESS(JoinPe);
  JoinPe(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
         sim::TimedFifo<uint64_t>& a, sim::TimedFifo<uint64_t>& b)
      : Pe(n, clk), a_(a), b_(b) { SC_THREAD(run); }
 private:
  void run() {
    while (auto x = accept(b_)) {
      for (int k = 0; k < 4; ++k) accept_also(a_);
      retire(1);
    }
    finish();
  }
  sim::TimedFifo<uint64_t>&a_, &b_;
};

json fork_join(size_t depth_a) {
  sim::ClockDomain clk(100.0);
  sim::TimedFifo<uint64_t> in("top.in", 4, kCycle, kCycle), a("top.a", depth_a, kCycle, kCycle),
      b("top.b", 4, kCycle, kCycle);
  test::SourcePe src("src", clk, {0, kCycle, 2 * kCycle}, in);
  ForkPe fork("fork", clk, in, a, b);
  JoinPe join("join", clk, a, b);
  in.bind(src.local(), fork.local());
  a.bind(fork.local(), join.local());
  b.bind(fork.local(), join.local());
  auto out = sim::run_to_completion(0);
  return {{"deadlock", out.deadlock}, {"message", out.deadlock_message()}};
}

}  // namespace

TEST(Deadlock, TooShallowFifoIsReportedWithNames) {
  auto r = test::run_isolated([] { return fork_join(2); }, 60);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.value["deadlock"].get<bool>());
  const auto msg = r.value["message"].get<std::string>();
  EXPECT_NE(msg.find("fork waits on top.a (full"), std::string::npos) << msg;
  EXPECT_NE(msg.find("join waits on top.b (empty"), std::string::npos) << msg;
}

TEST(Deadlock, DeepEnoughFifoCompletes) {
  auto r = test::run_isolated([] { return fork_join(4); }, 60);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_FALSE(r.value["deadlock"].get<bool>()) << r.value["message"];
}
