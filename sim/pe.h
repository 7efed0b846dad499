// Base of every timed processing element (PE).
//
// A PE handles one item per activation and advances its local time by what
// the hardware spends on it (DESIGN.md, "Transactions, not cycles"). The
// base does the bookkeeping every PE shares, from the timestamps alone:
//   accept(in)        an item enters at a = max(ready, item readable)
//   emit(out, x, L)   the result leaves at a + L cycles, later if the
//                     output FIFO is full (back-pressure stalls the pipeline)
//   retire(II)        the next item may enter at a + II + stall
// and measures II (time between accepted items), latency, busy time, and
// stall time split into starved (input empty) and back-pressured (output
// full).
#pragma once
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <systemc>

#include "sim/local_clock.h"
#include "sim/pe_rules.h"
#include "sim/stats.h"
#include "sim/time.h"
#include "sim/timed_fifo.h"

namespace edflow::sim {

class StallInjector;

class Pe : public sc_core::sc_module {
 public:
  Pe(const sc_core::sc_module_name& name, const ClockDomain& clk);

  LocalClock& local() { return clock_; }
  const ClockDomain& clock_domain() const { return clk_; }
  const StatGroup& stats() const { return stats_; }
  uint64_t items_in() const { return items_in_.value(); }
  uint64_t items_out() const { return items_out_.value(); }
  const Distribution& ii() const { return ii_; }
  const Distribution& latency() const { return latency_; }
  Tick busy_time() const { return busy_.value(); }
  Tick starved_time() const { return starved_.value(); }
  Tick backpressure_time() const { return backpressure_.value(); }
  bool finished() const { return clock_.finished(); }

  // Every PE constructed, for the end-of-run deadlock check and reports.
  static const std::vector<Pe*>& all();
  ~Pe() override;

  // Injected stalls (stall_injection.h): the PE pauses after an item as
  // the injector says; it takes the general path (windowed_) from now on.
  // The injector, made with stall_stats(), outlives the run.
  void inject_stalls(StallInjector* s) {
    injected_ = s;
    windowed_ = true;
  }
  StatGroup& stall_stats() { return stats_; }

 protected:
  Tick ready() const { return clock_.now(); }
  Tick accepted_at() const { return accept_; }
  Tick cycles(uint64_t n) const { return n * period_; }
  Tick period() const { return period_; }

  // Takes the next item; nullopt at the end of the stream.
  template <class T>
  std::optional<T> accept(TimedFifo<T>& in) {
    Tick when = 0;
    std::optional<T> x = in.pop_item(ready(), when);  // returned without a further move
    if (x) begin_item(when);
    return x;
  }

  // A source's item (no input FIFO): it starts at t, or when the PE is ready.
  void start_item_at(Tick t) { begin_item(std::max(t, ready())); }

  // A programmable full flag: pauses until at most `limit` items are in
  // `out` (found exactly from its reader's times); returns the pause.
  template <class T>
  Tick pause_until_level_at_most(TimedFifo<T>& out, size_t limit) {
    const Tick start = ready();
    const Tick t = out.when_level_at_most(limit, start);
    if (t == kNever)
      throw std::runtime_error(std::string(name()) + ": " + out.path() + " is no longer read");
    clock_.advance_to(t);
    return t - start;
  }

  // Takes a further input of the item being processed (a second operand):
  // it may only delay the item's start.
  template <class T>
  std::optional<T> accept_also(TimedFifo<T>& in) {
    Tick when = 0;
    std::optional<T> x = in.pop_item(accept_, when);
    if (x && when > accept_) {
      count(starved_, when - accept_);
      accept_ = when;
    }
    return x;
  }

  // Writes a result latency_cycles after the item was accepted (plus any
  // stall so far); returns the write time.
  template <class T, class U>
  Tick emit(TimedFifo<T>& out, U&& item, uint64_t latency_cycles) {
    const Tick want = pe_rules::emit_want(accept_, stall_, cycles(latency_cycles));
    const Tick w = out.push(std::forward<U>(item), want);
    stall_ += w - want;
    count(items_out_, 1);
    latency_.sample(w - accept_);
    return w;
  }

  // An output written without emit() at `out`: a non-blocking write that
  // succeeded (a rejected one is no output: a PE that drops counts as
  // items_out what its FIFO took, its latency from the accept as emit's),
  // or what a link delivers. `accepted`: the accept of the item it comes
  // from, if not the one in hand.
  void output_at(Tick out) { output_at(out, accept_); }
  void output_at(Tick out, Tick accepted) {
    count(items_out_, 1);
    latency_.sample(out - accepted);
  }

  // Ends the item: the next may enter ii_cycles after this one did, plus
  // the stalls it suffered. Yields to the kernel if a quantum ahead.
  void retire(uint64_t ii_cycles) { retire_after(cycles(ii_cycles)); }
  // The same with the initiation interval in ticks (links timed by bandwidth).
  // The common case (windows off, an II on its distribution's grid) makes
  // no call but in tail position, so it saves no registers (they were 14
  // of its ~45 instructions); anything else takes retire_slow(), the
  // simple form.
  void retire_after(Tick ii) {
    if (!windowed_ && (!has_accepted_ || ii_.sample_fast(accept_ - prev_accept_))) [[likely]] {
      has_accepted_ = true;
      prev_accept_ = accept_;
      const Tick next = pe_rules::next_ready(accept_, ii, stall_);
      busy_.add(ii, false);
      backpressure_.add(stall_, false);
      return clock_.advance_and_sync(next);
    }
    retire_slow(ii);
  }

  // accept(in) and retire_after(ii) for each item of the run already in
  // `in` (TimedFifo::take_written_run), the items into out[0, max): the
  // same times and counts as item by item, kept in locals and stored once;
  // a run that would reach the sync point stops before it, for accept()
  // to go on. The first item with `any_first` is taken if it is in `in`,
  // else only if it was written by ready(). Not for the first item ever
  // (its II sample is the first one's case). Returns how many were taken.
  template <class T>
  size_t accept_run(TimedFifo<T>& in, T* out, size_t max, Tick ii, bool any_first = false) {
    if (windowed_ || !has_accepted_) return 0;
    Tick t = ready(), prev = accept_, starved = 0;
    const size_t k = in.take_written_run(t, ii, max, clock_.next_sync(), any_first,
                                         [&](T&& item, Tick r, Tick at) {
                                           *out++ = std::move(item);
                                           starved += r - at;
                                           ii_.sample(r - prev);
                                           prev = r;
                                         });
    if (k) {
      starved_.add(starved, false);
      items_in_.add(k, false);
      busy_.add(k * ii, false);
      accept_ = prev_accept_ = prev;
      stall_ = 0;
      clock_.advance_and_sync(t);  // below the sync point: lets waiters see the progress
    }
    return k;
  }

  // No more input: closes the outputs and gives an infinite horizon.
  template <class... Fifos>
  void finish(Fifos&... outs) {
    [[maybe_unused]] const Tick t = std::max(ready(), last_out_time());
    (outs.close(t), ...);
    clock_.finish();
  }

  StatGroup& stat_group() { return stats_; }

  // Adds to one of the counters a PE updates on every item (its own and
  // Stage's work_). Windows (stat_windows.h, for power over time) are on
  // or off for all the counters made while the platform is built, so the
  // PE keeps one flag (Counter::add).
  void count(Counter& c, uint64_t n) { c.add(n, windowed_); }

 private:
  // begin_item and retire_after are here, not in pe.cpp, so that they can
  // be inlined into a PE's item loop (Stage::advance): begin_item's call
  // and return were ~9 of its ~17 instructions per item. (Forcing it, and
  // advance into chain_step, with always_inline cost 1.5 % more
  // instructions: spills.)
  void begin_item(Tick t) {
    if (t > ready()) count(starved_, pe_rules::starved(t, ready()));
    accept_ = t;
    stall_ = 0;
    count(items_in_, 1);
  }
  Tick last_out_time() const { return accept_ + stall_; }
  // retire_after() as defined (its II not counted yet).
  [[gnu::noinline]] void retire_slow(Tick ii) {
    if (has_accepted_) ii_.sample(accept_ - prev_accept_);
    has_accepted_ = true;
    prev_accept_ = accept_;
    Tick next = pe_rules::next_ready(accept_, ii, stall_);
    count(busy_, ii);
    count(backpressure_, stall_);
    if (injected_) next += cycles(injected_next());  // a pause before the next item
    clock_.advance_to(next);
    clock_.maybe_sync();
  }

  const ClockDomain& clk_;
  StatGroup stats_;
  // What accept, emit and retire touch on every item, together: the
  // item's times, the clock period (a copy: the domain is another object's
  // member, a load through clk_ on every cycles()), the counters (which
  // are next to each other in stats_'s arena) and the local clock (its
  // hot fields first), from a line's start: two lines.
  alignas(64) Tick accept_ = 0;
  Tick stall_ = 0;
  Tick prev_accept_ = 0;
  const Tick period_;
  bool has_accepted_ = false;
  // Windows on when the PE was made (count() takes Counter's path), or an
  // injected stall: retire takes retire_slow, accept_run takes no run.
  bool windowed_;
  // The distributions are made first: each takes three lines of stats_'s
  // arena (aligned to one, its hot fields in the first), and the counters
  // after them, 32 bytes each, then share lines with Stage's work_time:
  // five lines per item (made after the counters, the distributions'
  // lines and work_time's made it seven).
  Distribution& ii_;
  Distribution& latency_;
  Counter& items_in_;
  Counter& items_out_;
  Counter& busy_;
  Counter& starved_;
  Counter& backpressure_;
  LocalClock clock_;
  StallInjector* injected_ = nullptr;
  uint64_t injected_next();  // stall_injection.cpp: the injector's next pause, cycles
};

}  // namespace edflow::sim
