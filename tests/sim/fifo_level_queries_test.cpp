// The FIFO's time-dependent level queries (the programmable full flags and
// empty checks of the DVS state machine, the output packer and the USB link)
// and its occupancy histogram against a count by hand from every item's
// write and read time.
#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "sim/run.h"
#include "tests/sim/test_pes.h"
#include "tests/support/isolated.h"
#include "tests/support/lcg.h"

using namespace edflow;
using nlohmann::json;
using sim::Tick;

namespace {

constexpr Tick kCycle = 10'000;  // 100 MHz

using test::Lcg;

// Writes n items in bursts and pauses; before each write asks (if `ask`)
// the FIFO how full it is (and when it will be at most `limit` full) then.
// Only one side asks in a run: each side's question waits for the other's
// progress, so two asking at the same time would wait for each other.
class ProbingWriter : public sim::Pe {
 public:
  SC_HAS_PROCESS(ProbingWriter);
  ProbingWriter(const sc_core::sc_module_name& n, const sim::ClockDomain& clk, uint64_t items,
                size_t limit, bool ask, sim::TimedFifo<uint64_t>& out)
      : Pe(n, clk), items_(items), limit_(limit), ask_(ask), out_(out) {
    SC_THREAD(run);
  }
  struct Ask {
    uint64_t written;  // items written before the question
    Tick t;            // the time asked about (not before the last write)
    size_t level;
    bool at_least_2, at_least_limit;
    Tick level_at_most_limit;
  };
  std::vector<Ask> asks;
  std::vector<Tick> writes;

 private:
  void run() {
    Lcg g{7};
    Tick t = 0;
    for (uint64_t i = 0; i < items_; ++i) {
      t += (g.next(32) == 0 ? 100 : g.next(3)) * kCycle;  // bursts fill the FIFO
      start_item_at(t);
      if (!ask_) {
        writes.push_back(emit(out_, i, g.next(3)));
        retire(0);
        continue;
      }
      Ask a{i, std::max(accepted_at(), writes.empty() ? Tick{0} : writes.back()), 0, false, false, 0};
      a.level = out_.level_at_writer(accepted_at());
      a.at_least_2 = out_.at_least_at_writer(2, accepted_at());
      a.at_least_limit = out_.at_least_at_writer(limit_, accepted_at());
      a.level_at_most_limit = out_.when_level_at_most(limit_, accepted_at());
      asks.push_back(a);
      writes.push_back(emit(out_, i, g.next(3)));
      retire(0);
    }
    finish(out_);
  }
  uint64_t items_;
  size_t limit_;
  bool ask_;
  sim::TimedFifo<uint64_t>& out_;
};

// Reads with an uneven II; before each read asks whether the FIFO is empty
// and how full it is at its time.
class ProbingReader : public sim::Pe {
 public:
  SC_HAS_PROCESS(ProbingReader);
  ProbingReader(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
                bool ask, sim::TimedFifo<uint64_t>& in)
      : Pe(n, clk), ask_(ask), in_(in) {
    SC_THREAD(run);
  }
  struct Ask {
    uint64_t read;  // items read before the question
    Tick t;
    bool empty;
    size_t level;
  };
  std::vector<Ask> asks;
  std::vector<Tick> reads;

 private:
  void run() {
    Lcg g{11};
    for (;;) {
      const Tick t = ready();
      if (ask_) asks.push_back({reads.size(), t, in_.empty_at_reader(t), in_.level_at_reader(t)});
      if (!accept(in_)) break;
      reads.push_back(accepted_at());
      retire(1 + g.next(5));
    }
    finish();
  }
  bool ask_;
  sim::TimedFifo<uint64_t>& in_;
};

// The occupancy histogram by its definition: every write and read in time
// order, reads first at equal times, the time between them at the level
// before. Counts the levels whose time, and the totals, that differ.
uint64_t occupancy_wrong(const sim::LevelHistogram& h, const std::vector<Tick>& writes,
                         const std::vector<Tick>& reads) {
  std::vector<std::pair<Tick, int>> events;  // (time, +1 write / -1 read): reads sort first
  for (Tick w : writes) events.emplace_back(w, +1);
  for (Tick r : reads) events.emplace_back(r, -1);
  std::sort(events.begin(), events.end());
  std::vector<Tick> time_at(h.max_level() + 1, 0);
  size_t level = 0, max_seen = 0;
  Tick at = 0;
  for (auto [t, step] : events) {
    time_at.at(level) += t - at;
    if (t > at) max_seen = std::max(max_seen, level);
    at = t;
    level += step;
  }
  uint64_t wrong = (h.total_time() != at) + (h.max_seen() != max_seen);
  for (size_t l = 0; l < time_at.size(); ++l) wrong += h.time_at(l) != time_at[l];
  return wrong;
}

// Runs the pair and counts the answers that differ from the count by hand.
json probe(size_t depth, size_t limit, Tick quantum, bool writer_asks) {
  const uint64_t n = 3000;
  sim::ClockDomain clk(100.0);
  sim::TimedFifo<uint64_t> f("top.fifo", depth, kCycle, kCycle);
  ProbingWriter w("writer", clk, n, limit, writer_asks, f);
  ProbingReader r("reader", clk, !writer_asks, f);
  f.bind(w.local(), r.local());
  const auto outcome = sim::run_to_completion(quantum);
  json j{{"deadlock", outcome.deadlock}, {"reads", r.reads.size()}};
  if (r.reads.size() != n) return j;
  const auto& wr = w.writes;
  const auto& rd = r.reads;
  uint64_t wrong = 0, reads_after_t = 0, empty_with_unread = 0, paused = 0;
  for (const auto& a : w.asks) {
    // In the FIFO at t: the items written so far not yet read by t.
    size_t level = 0;
    for (uint64_t k = 0; k < a.written; ++k) level += rd[k] > a.t;
    // At most `limit` in it from the first time each further read brings it there.
    Tick at_most = a.t;
    if (limit < depth && a.written > limit) at_most = std::max(a.t, rd[a.written - limit - 1]);
    wrong += a.level != level || a.at_least_2 != (level >= 2) ||
             a.at_least_limit != (level >= limit) || a.level_at_most_limit != at_most;
    reads_after_t += level > 0 && a.written > 0 && rd[a.written - 1] > a.t;
    paused += at_most > a.t;
  }
  for (const auto& a : r.asks) {
    size_t level = 0;
    for (uint64_t k = a.read; k < n; ++k) level += wr[k] <= a.t;
    wrong += a.empty != (level == 0) || a.level != level;
    empty_with_unread += level == 0 && a.read < n && wr[a.read] > a.t;
  }
  j["wrong"] = wrong;
  j["occupancy_wrong"] = occupancy_wrong(f.occupancy(), wr, rd);
  j["asks"] = w.asks.size() + r.asks.size();
  j["reads_after_t"] = reads_after_t;
  j["empty_with_unread"] = empty_with_unread;
  j["paused"] = paused;
  return j;
}

std::string probe_label(size_t depth, Tick quantum, bool writer_asks) {
  return "depth " + std::to_string(depth) + ", quantum " + std::to_string(quantum) +
         (writer_asks ? ", writer asks" : ", reader asks");
}

// One probe run in its own process, which must read every item without a
// deadlock (ASSERT_NO_FATAL_FAILURE at the caller).
void run_probe(size_t depth, size_t limit, Tick quantum, bool writer_asks, json& out) {
  auto res = test::run_isolated([&] { return probe(depth, limit, quantum, writer_asks); }, 120);
  ASSERT_TRUE(res.ok) << res.error;
  out = std::move(res.value);
  ASSERT_FALSE(out["deadlock"].get<bool>());
  ASSERT_EQ(out["reads"].get<uint64_t>(), 3000u);
}

}  // namespace

// Every answer is exact for FIFO depths that are and are not powers of two,
// with decoupling off and on; the runs reach the cases the queries shortcut
// (reads after the time asked, a writer ahead of an empty-at-t reader, a
// full level reached only by a later read).
TEST(FifoLevelQueries, MatchACountByHand) {
  for (size_t depth : {7u, 16u})
    for (Tick quantum : {Tick{0}, Tick{50} * kCycle, Tick{1'000'000'000}}) {
      const size_t limit = depth - 2;
      for (bool writer_asks : {true, false}) {
        SCOPED_TRACE(probe_label(depth, quantum, writer_asks));
        json j;
        ASSERT_NO_FATAL_FAILURE(run_probe(depth, limit, quantum, writer_asks, j));
        EXPECT_EQ(j["wrong"].get<uint64_t>(), 0u) << "of " << j["asks"];
        EXPECT_EQ(j["occupancy_wrong"].get<uint64_t>(), 0u);
        if (writer_asks) {
          EXPECT_GT(j["reads_after_t"].get<uint64_t>(), 100u);
          EXPECT_GT(j["paused"].get<uint64_t>(), 100u);
        } else {
          EXPECT_GT(j["empty_with_unread"].get<uint64_t>(), 50u);
        }
      }
    }
}

// The occupancy accounting merges the write and read times still in the
// ring's slots: exact at depths below, at and above its batch and ring
// sizes (a power of two fills the ring with pending writes when full),
// whichever side asks and so runs ahead, and with decoupling off and on.
TEST(FifoLevelQueries, OccupancyMatchesItsDefinition) {
  for (size_t depth : {1u, 2u, 5u, 32u, 64u, 100u, 128u})
    for (Tick quantum : {Tick{0}, Tick{1'000'000'000}})
      for (bool writer_asks : {true, false}) {
        SCOPED_TRACE(probe_label(depth, quantum, writer_asks));
        json j;
        ASSERT_NO_FATAL_FAILURE(run_probe(depth, depth, quantum, writer_asks, j));
        EXPECT_EQ(j["occupancy_wrong"].get<uint64_t>(), 0u);
      }
}
