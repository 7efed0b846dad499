// Level queries must never wait for each other (issue 18). A writer paused
// on a FIFO's programmable full flag waits for its reader to read; a reader
// that asks the FIFO's level at its own, later, time waited for the
// writer's horizon to pass that time, which a paused writer never moves:
// each polled the other for ever. And a run asked to stop (SIGTERM) while
// a process spins in a level query must stop, not wait for the spin.
#include <chrono>
#include <csignal>
#include <cstdint>
#include <thread>

#include <gtest/gtest.h>

#include "sim/interrupt.h"
#include "sim/pe.h"
#include "sim/run.h"
#include "tests/support/isolated.h"

using namespace edflow;
using nlohmann::json;
using sim::Tick;

namespace {

constexpr Tick kCycle = 10'000;

// Writes an item per cycle, pausing while more than `limit` are in the FIFO.
class FlaggedWriter : public sim::Pe {
 public:
  SC_HAS_PROCESS(FlaggedWriter);
  FlaggedWriter(const sc_core::sc_module_name& n, const sim::ClockDomain& clk, uint64_t items,
                size_t limit, sim::TimedFifo<uint64_t>& out)
      : Pe(n, clk), items_(items), limit_(limit), out_(out) {
    SC_THREAD(run);
  }
  Tick paused = 0;

 private:
  void run() {
    for (uint64_t i = 0; i < items_; ++i) {
      start_item_at(i * kCycle);
      paused += pause_until_level_at_most(out_, limit_);
      emit(out_, i, 1);
      retire(1);
    }
    finish(out_);
  }
  uint64_t items_;
  size_t limit_;
  sim::TimedFifo<uint64_t>& out_;
};

// Reads slowly and, after each item, asks the level and whether the FIFO
// is empty at its next time (as the DVS interface's skip check and the USB
// link's end of packet do): its time runs ahead of the writer's.
class LevelAskingReader : public sim::Pe {
 public:
  SC_HAS_PROCESS(LevelAskingReader);
  LevelAskingReader(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
                    sim::TimedFifo<uint64_t>& in)
      : Pe(n, clk), in_(in) {
    SC_THREAD(run);
  }
  uint64_t level_sum = 0, empties = 0, items = 0;

 private:
  void run() {
    while (accept(in_)) {
      ++items;
      retire(200);
      level_sum += in_.level_at_reader(ready());
      empties += in_.empty_at_reader(ready());
    }
    finish();
  }
  sim::TimedFifo<uint64_t>& in_;
};

json paused_writer_and_asking_reader(Tick quantum) {
  sim::ClockDomain clk(100.0);
  sim::TimedFifo<uint64_t> f("top.fifo", 16, kCycle, kCycle);
  FlaggedWriter w("writer", clk, 300, 4, f);
  LevelAskingReader r("reader", clk, f);
  f.bind(w.local(), r.local());
  const auto outcome = sim::run_to_completion(quantum);
  return {{"deadlock", outcome.deadlock}, {"items", r.items},   {"level_sum", r.level_sum},
          {"empties", r.empties},         {"paused", w.paused}, {"end", outcome.end_time}};
}

TEST(LevelQueryLiveness, AReaderAskingAheadOfAPausedWriterEnds) {
  json ref;
  for (Tick quantum : {Tick{0}, 100 * kCycle, 100'000'000 * kCycle}) {
    auto res = test::run_isolated([&] { return paused_writer_and_asking_reader(quantum); }, 20);
    ASSERT_TRUE(res.ok) << "quantum " << quantum << ": " << res.error;
    const json& j = res.value;
    EXPECT_FALSE(j["deadlock"].get<bool>());
    EXPECT_EQ(j["items"], 300);
    EXPECT_GT(j["paused"].get<Tick>(), 0u);
    if (ref.is_null()) ref = j;
    EXPECT_EQ(j, ref) << "quantum " << quantum;  // the quantum changes nothing
  }
}

// Advances its time for ever and never reads: a writer paused on the full
// flag polls it without end.
class NeverReads : public sim::Pe {
 public:
  SC_HAS_PROCESS(NeverReads);
  NeverReads(const sc_core::sc_module_name& n, const sim::ClockDomain& clk) : Pe(n, clk) {
    SC_THREAD(run);
  }

 private:
  void run() {
    for (;;) {
      local().advance_to(local().now() + 50 * kCycle);
      local().maybe_sync();
    }
  }
};

TEST(LevelQueryLiveness, SigtermStopsAWriterSpinningOnTheFullFlag) {
  auto res = test::run_isolated(
      [] {
        sim::ClockDomain clk(100.0);
        sim::TimedFifo<uint64_t> f("top.fifo", 16, kCycle, kCycle);
        FlaggedWriter w("writer", clk, 100, 4, f);
        NeverReads r("reader", clk);
        f.bind(w.local(), r.local());
        sim::install_interrupt_handler();
        std::thread killer([] {
          std::this_thread::sleep_for(std::chrono::milliseconds(300));
          ::kill(::getpid(), SIGTERM);
        });
        const auto t0 = std::chrono::steady_clock::now();
        const auto outcome = sim::run_to_completion(100 * kCycle);
        killer.join();
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return json{{"halted", outcome.halted},
                    {"deadlock", outcome.deadlock},
                    {"reason", sim::to_string(sim::stop_reason())},
                    {"wall", wall}};
      },
      30);
  ASSERT_TRUE(res.ok) << res.error;
  const json& j = res.value;
  EXPECT_TRUE(j["halted"].get<bool>());
  EXPECT_FALSE(j["deadlock"].get<bool>());
  EXPECT_EQ(j["reason"], "signal");
  EXPECT_LT(j["wall"].get<double>(), 0.3 + sim::kDrainGraceS + 3.0);
}

}  // namespace
