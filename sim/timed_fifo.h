// A bounded FIFO whose items carry simulated time: the channel between PEs,
// the blocking SystemC shell around the time-stamped FIFO rules
// (sim/fifo_timing.h: when item n is written and read) and its occupancy
// accounting (sim/fifo_occupancy.h).
//
// Writers and readers run on their own local time (LocalClock) and may be
// ahead of the kernel. The rules' formulas
//     w_n = max(t_writer, r_{n-D} + free_latency, w_{n-1})
//     r_n = max(t_reader, w_n + latency, r_{n-1})
// alone decide the timing; the kernel is only asked to block
// a process when the item or the slot it needs has not been produced yet in
// simulation order. So the statistics do not depend on how far processes
// run ahead (the smart-FIFO idea, Helmstetter et al., DATE 2013).
//
// Time-dependent questions (is there room at t? how full is it at t?) are
// answered exactly with the other side's horizon (see LocalClock).
#pragma once
#include <algorithm>
#include <bit>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <systemc>

#include "sim/blocking.h"
#include "sim/deferred_wakes.h"
#include "sim/fifo_occupancy.h"
#include "sim/fifo_timing.h"
#include "sim/first_occurrence.h"
#include "sim/level_observer.h"
#include "sim/local_clock.h"
#include "sim/stats.h"
#include "sim/time.h"

namespace edflow::sim {

// What every FIFO offers regardless of its item type: reports, the
// end-of-run accounting, and the list of all FIFOs.
class FifoBase : public ArrivalBound, public DeferredWake {
 public:
  FifoBase();
  ~FifoBase() override;
  virtual const std::string& path() const = 0;
  virtual size_t depth() const = 0;
  virtual const LevelHistogram& occupancy() const = 0;
  virtual const StatGroup& stats() const = 0;
  virtual std::string writer_name() const = 0;
  virtual std::string reader_name() const = 0;
  virtual void finalize(Tick end) = 0;
  // The latest write or read time so far.
  virtual Tick last_activity() const = 0;
  // Appends its writer and reader if they are blocked on it now.
  virtual void add_blocked(std::vector<BlockedProcess>& out) const = 0;
  static const std::vector<FifoBase*>& all();
  // When it first held `depth` items, and the index of the write that filled it.
  const FirstOccurrence& first_full() const { return first_full_; }
  // Observes its level from now on (null: no more); before the run.
  void observe(LevelObserver* o) { observer_ = o; }

 protected:
  FirstOccurrence first_full_;
  LevelObserver* observer_ = nullptr;
};

template <class T>
class TimedFifo : public FifoBase {
 public:
  struct Popped {
    // Built in place in pop()'s optional: a token is copied once out of its
    // slot, not twice (EdflowToken ~400 B, PatchToken ~3 KB per copy).
    Popped(T&& i, Tick t) : item(std::move(i)), time(t) {}
    T item;
    Tick time;  // when the reader took it
  };

  // latency: write to earliest read; free_latency: read to earliest reuse of
  // the slot by a write (a registered full flag: one cycle).
  TimedFifo(std::string path, size_t depth, Tick latency, Tick free_latency)
      : path_(check_depth(std::move(path), depth)),
        stats_(path_),
        q_(depth, latency, free_latency, kMinRing),
        pushes_(stats_.counter("pushes", "items", "items written", q_.last_push_at())),
        pops_(stats_.counter("pops", "items", "items read", q_.last_pop_at())),
        writer_blocked_(stats_.counter("writer_blocked_time", "ps",
                                       "time the writer waited for a free slot")),
        reader_starved_(stats_.counter("reader_starved_time", "ps",
                                       "time the reader waited for an item")),
        rejected_(stats_.counter("rejected", "items", "non-blocking writes refused: FIFO full")),
        occupancy_(stats_.level_histogram("occupancy", "fill level over simulated time", depth,
                                          static_cast<double>(kPsPerUs))),
        occ_(occupancy_, first_full_, this, &observer_) {}

  TimedFifo(const TimedFifo&) = delete;
  TimedFifo& operator=(const TimedFifo&) = delete;
  ~TimedFifo() override {
    if (wake_deferred_) DeferredWakes::forget(this);
  }

  void bind(LocalClock& writer, LocalClock& reader) {
    writer_ = &writer;
    reader_ = &reader;
  }
  void set_writer(LocalClock& writer) { writer_ = &writer; }
  void set_reader(LocalClock& reader) { reader_ = &reader; }

  const std::string& path() const override { return path_; }
  size_t depth() const override { return q_.depth(); }
  const StatGroup& stats() const override { return stats_; }
  // The power module whose streams it is (sim/power_decl.h), said by the
  // block that builds it.
  void declare_power(std::string module) { stats_.declare_power(fifo_power(std::move(module))); }
  const LevelHistogram& occupancy() const override { return occupancy_; }
  std::string writer_name() const override { return writer_ ? writer_->owner() : "?"; }
  std::string reader_name() const override { return reader_ ? reader_->owner() : "?"; }
  uint64_t pushed() const { return q_.pushed(); }
  uint64_t popped() const { return q_.popped(); }
  bool closed() const { return closed_; }
  // When item n was written and read (one of the last items: its slot is
  // overwritten a ring's size later): what a work trace records.
  Tick written_at(uint64_t n) const { return q_.slot(n).written; }
  Tick read_at(uint64_t n) const { return q_.slot(n).read; }
  Tick free_latency() const { return q_.free_latency(); }

  // Blocking write at local time t; returns the time it was written (>= t).
  // By reference: the item is copied once, into its slot.
  Tick push(const T& item, Tick t) { return push(T(item), t); }
  Tick push(T&& item, Tick t) {
    if (q_.full()) [[unlikely]] wait_for_room();
    const Tick w = q_.write_time(t);
    writer_blocked_.add(w - t, windowed_);
    store(std::move(item), w);
    return w;
  }

  // Non-blocking write at t: false (and counted) if there is no room at t.
  bool try_push(T item, Tick t) {
    for (;;) {
      if (!q_.full()) {
        if (q_.slot_free_from(t) > t) break;
        store(std::move(item), std::max(t, q_.last_push()));
        return true;
      }
      // The slot's occupant is unread: can the reader free it by t?
      if (reader_->finished() || reader_->horizon() + q_.free_latency() > t) break;
      reader_->wait_for_horizon();
    }
    ++rejected_;
    return false;
  }

  // Blocking read at local time t; nullopt when the writer closed the FIFO
  // and every item was read.
  std::optional<Popped> pop(Tick t) {
    Slot* s = take(t);
    if (!s) return std::nullopt;
    return std::optional<Popped>(std::in_place, std::move(s->item), s->read);
  }
  // The same, the read time into `when`: the item is moved once, from its
  // slot into the optional the caller keeps (a PE's accept()), where pop()
  // would need a second move out of Popped.
  std::optional<T> pop_item(Tick t, Tick& when) {
    std::optional<T> out;
    if (Slot* s = take(t)) {
      out.emplace(std::move(s->item));
      when = s->read;
    }
    return out;
  }

  // Reads the run of items already written by the reader's time, as
  // successive take()s of a reader whose next time is `step` after each
  // read (a PE that accepts and retires an item per `step`, no output):
  // item i+1 is read only if it was written by t_{i+1} = r_i + step, at
  // r = max(t, w + latency, last read), as take() times it. Stops short of
  // anything take() does besides the timing and the counts, for take() to
  // do: a wait (nothing written yet), a writer to wake, the accounting
  // batch's end, windows, and a next time at `stop_at` or later (the
  // reader's sync point). With `any_first` the first item is read if it
  // is in the FIFO at all (whenever it was written: a take() that does
  // not wait). each(item, r, t) is told of every read; t is updated to
  // the time after the last. Returns how many were read.
  template <class Each>
  size_t take_written_run(Tick& t, Tick step, size_t max, Tick stop_at, bool any_first,
                          Each&& each) {
    if (writer_waiting_ || windowed_) return 0;
    const uint64_t nw = q_.pushed();
    uint64_t nr = q_.popped();
    // The last read before the batch ends must leave the countdown above 0.
    const size_t budget = until_account_ - 1;
    if (max > budget) max = budget;
    const Tick latency = q_.latency();
    Tick now = t, last = q_.last_pop(), starved = 0;
    size_t k = 0;
    while (k < max && nr < nw) {
      Slot& s = q_.slot(nr);
      if (s.written > now && !(any_first && k == 0)) break;
      const Tick r = std::max({now, s.written + latency, last});
      const Tick next = r + step;
      if (next >= stop_at) break;
      s.read = r;
      starved += r - now;
      each(std::move(s.item), r, now);
      last = r;
      now = next;
      ++nr;
      ++k;
    }
    if (k) {
      reader_starved_.add(starved, false);
      pops_.add(k, false);
      q_.commit_reads(nr, last);
      until_account_ -= k;
      t = now;
    }
    return k;
  }

  // The writer is done: once drained, pop() returns nullopt.
  void close(Tick t) {
    closed_ = true;
    close_time_ = std::max(t, q_.last_push());
    if (reader_waiting_) notify(push_event_, reader_waiting_);
    writer_->signal_progress();
  }

  // Reader side, before reading at t: how many items are in the FIFO at t.
  // A writer paused on this FIFO's full flag (when_level_at_most) that
  // still needs a read writes nothing more until this reader reads again,
  // at t or later and after this question: the count is final, whatever the
  // writer's horizon (which stays at the pause's start). Waiting for that
  // horizon instead was a livelock, each side polling for the other (issue
  // 18: the output packer and the USB link at 20 Meps).
  size_t level_at_reader(Tick t) {
    for (;;) {
      const bool exact = closed_ || writer_needs_a_read() || writer_->finished() ||
                         q_.unread() == q_.depth() || writer_->horizon() > t;
      if (exact) return q_.count_written_by(t);
      writer_->wait_for_horizon();
    }
  }

  // Writer side: are at least n items in the FIFO at t? With fewer than n
  // unread, item k = pushed() - n was read, and its read time alone decides,
  // now and without waiting: read after t, it and the n - 1 after it are in
  // the FIFO at t; read by t, at most n - 1 are (reads only go up, and a
  // read still to come can only lower the level at t). A programmable full
  // flag asked on every event (the DVS state machine, most of whose events
  // are dropped at a high rate) so needs no search of the reads after t.
  bool at_least_at_writer(size_t n, Tick t) {
    t = std::max(t, q_.last_push());
    if (q_.unread() < n) return q_.at_least_without_more_reads(n, t);
    return level_at_writer(t) >= n;
  }
  // The same by the level's definition (tests compare the two).
  [[gnu::noinline]] bool at_least_at_writer_search(size_t n, Tick t) {
    t = std::max(t, q_.last_push());
    const uint64_t most = q_.unread() + (q_.popped() - q_.first_read_after(t));
    if (most < n) return false;
    return level_at_writer(t) >= n;
  }

  // Reader side: is the FIFO empty at t (nothing written by t unread)?
  bool empty_at_reader(Tick t) {
    // Write times only go up: the oldest unread item alone says whether one
    // was written by t (a writer running ahead leaves many after t, which a
    // search over all of them would walk on every call). Written after t, it
    // also says no later write can come by t: the answer needs no waiting.
    for (;;) {
      if (q_.unread()) return q_.slot(q_.popped()).written > t;
      if (closed_ || writer_->finished() || writer_->horizon() > t) return true;
      writer_->wait_for_horizon();  // an item written meanwhile answers at once
    }
  }

  // Writer side, at t (not before its last write): how many items are in
  // the FIFO at t: the unread ones plus those read after t.
  size_t level_at_writer(Tick t) {
    t = std::max(t, q_.last_push());
    for (;;) {
      if (q_.unread() == 0 || reader_->finished() || reader_->horizon() > t) return q_.level_at(t);
      reader_->wait_for_horizon();
    }
  }

  // Writer side: the first time from `from` on (not before the last write)
  // at which at most `limit` items are in the FIFO. A programmable full
  // flag: the writer pauses until then. kNever if the reader stopped.
  Tick when_level_at_most(size_t limit, Tick from) {
    from = std::max(from, q_.last_push());
    // The flag is mostly clear at once: within the limit already and no read
    // after `from` (reads only go up), so the level at `from` is the unread
    // count. A subset of the cases in which the search returns `from`; kept
    // here so that the check inlines into the writer's loop (the search's
    // call was ~50 instructions per item for the output packer and the
    // multiplexer).
    if (limit >= q_.depth() || (q_.unread() <= limit && q_.last_pop() <= from)) return from;
    return when_level_at_most_search(limit, from);
  }
  // The same without the inline case (tests compare the two).
  [[gnu::noinline]] Tick when_level_at_most_search(size_t limit, Tick from) {
    from = std::max(from, q_.last_push());
    for (;;) {
      if (q_.unread() <= limit) return q_.level_at_most_from(limit, from);
      if (reader_->finished()) return kNever;
      paused_at_most_ = limit;  // level_at_reader
      reader_->wait_for_horizon();
      paused_at_most_ = kNotPaused;
    }
  }

  // ArrivalBound: the earliest time a next item could be readable.
  Tick earliest_arrival(int depth) const override {
    if (q_.unread()) return q_.next_readable();
    if (closed_ || !writer_) return kNever;
    const Tick h = writer_->horizon(depth);
    return h == kNever ? kNever : h + q_.latency();
  }

  // Closes the occupancy accounting at the end of the run.
  void finalize(Tick end) override { occ_.finish(q_, end); }
  Tick last_activity() const override { return std::max(q_.last_push(), q_.last_pop()); }
  void add_blocked(std::vector<BlockedProcess>& out) const override {
    if (writer_waiting_) out.push_back({writer_->owner(), path_, "full", writer_blocked_at_});
    if (reader_waiting_) out.push_back({reader_->owner(), path_, "empty", reader_blocked_at_});
  }

 private:
  struct Slot {
    T item{};
    Tick written = 0;
    Tick read = 0;
  };

  // The path, once the depth is known to be valid.
  static std::string check_depth(std::string path, size_t depth) {
    if (depth == 0 || depth > (1u << 24))
      throw std::invalid_argument("FIFO " + path + ": depth " + std::to_string(depth) +
                                  " is outside [1, 16777216]");
    return path;
  }

  // The read of pop(): waits for an item, does the timing and accounting
  // and returns its slot (the item still in it, to be moved out before the
  // process next yields), or nullptr at the end of the stream.
  Slot* take(Tick t) {
    if (q_.unread() == 0) [[unlikely]] {
      if (closed_) return nullptr;
      wait_for_item();
      if (q_.unread() == 0) return nullptr;
    }
    const Tick r = q_.read_time(t);
    reader_starved_.add(r - t, windowed_);
    Slot& s = q_.read(r);
    pops_.add(1, windowed_);
    if (writer_waiting_) [[unlikely]] wake_writer();
    reader_->signal_progress();
    maybe_account();
    return &s;
  }

  void store(T&& item, Tick w) {
    q_.write(w).item = std::move(item);
    pushes_.add(1, windowed_);
    if (reader_waiting_) [[unlikely]] wake_reader();
    writer_->signal_progress();
    maybe_account();
  }

  // Occupancy over time (sim/fifo_occupancy.h). The two sides run on their
  // own local times, so a write or read is added only once the other side's
  // horizon shows that nothing earlier can still come; at the end
  // everything is added.
  void account(bool all) {
    occ_.merge(q_);
    // Now at most one side has times pending.
    apply_past_other_side<true>(all);
    apply_past_other_side<false>(all);
  }
  // One side's pending times (reads, or writes) go in while the other
  // side's horizon is past them (a read: not before it). Its local time,
  // never above its horizon, often says so already; the horizon itself
  // walks the lookahead chain (through a stage chain's inner FIFOs, up to
  // its head), so it is asked at most once: adding times changes nothing
  // it depends on.
  template <bool kReads>
  void apply_past_other_side(bool all) {
    uint64_t& next = kReads ? occ_.next_read() : occ_.next_write();
    const uint64_t end = kReads ? q_.popped() : q_.pushed();
    if (next >= end) return;
    LocalClock& other = kReads ? *writer_ : *reader_;
    const bool any = all || (kReads ? writer_done() : reader_->finished());
    Tick h = any ? kNever : other.now();  // <= its horizon: walked only if not enough
    const auto past = [&](Tick t) { return kReads ? h >= t : h > t; };
    bool walked = false;
    for (; next < end; ++next) {
      const Tick t = kReads ? q_.slot(next).read : q_.slot(next).written;
      if (!any && !past(t)) {
        if (walked) break;
        h = other.horizon();
        walked = true;
        if (!past(t)) break;
      }
      occ_.apply(q_, t, !kReads);
    }
  }
  // The merge asks the other side's horizon, which walks the pipeline's
  // lookahead chain; batching it keeps that off the per-item path. A
  // countdown of writes and reads, so the per-item cost is a decrement.
  void maybe_account() {
    if (--until_account_ == 0) account_batch_now();
  }
  // Out of line: inlined, the merge loop's registers were saved and
  // restored on every push and read.
  [[gnu::noinline]] void account_batch_now() {
    account(false);
    until_account_ = occ_.batch(q_, kAccountBatch);
  }
  static constexpr size_t kAccountBatch = 64;
  // The ring holds at least two batches, so that the times the occupancy
  // accounting still needs are not overwritten within a batch.
  static constexpr size_t kMinRing = 2 * kAccountBatch;
  bool writer_done() const { return closed_ || writer_->finished(); }

  // The blocking and waking halves of push() and take(), out of line: a
  // write or read that neither waits nor wakes (every one inside a stage
  // chain) then keeps fewer registers live, and saves and restores fewer.
  [[gnu::noinline]] void wait_for_room() {
    while (q_.full()) wait_blocked(pop_event_, writer_waiting_, writer_blocked_at_, *writer_);
  }
  [[gnu::noinline]] void wait_for_item() {
    reader_->set_awaiting(this);
    while (q_.unread() == 0 && !closed_)
      wait_blocked(push_event_, reader_waiting_, reader_blocked_at_, *reader_);
    reader_->set_awaiting(nullptr);
  }
  // A reader woken now could read a batch, a writer write one (deferred_wakes.h).
  [[gnu::noinline]] void wake_reader() {
    if (q_.unread() >= q_.depth() - q_.depth() / 2 || !DeferredWakes::enabled())
      notify(push_event_, reader_waiting_);
    else defer_wake();
  }
  [[gnu::noinline]] void wake_writer() {
    if (q_.unread() <= q_.depth() / 2 || !DeferredWakes::enabled())
      notify(pop_event_, writer_waiting_);
    else defer_wake();
  }

  // Blocks on ev until notify() clears the flag; the flag and the time are
  // what a deadlock report reads (add_blocked).
  void wait_blocked(sc_core::sc_event& ev, bool& flag, Tick& since, const LocalClock& who) {
    flag = true;
    since = who.now();
    DeferredWakes::yielding();
    sc_core::wait(ev);
  }

  void defer_wake() {
    if (wake_deferred_) return;
    wake_deferred_ = true;
    DeferredWakes::defer(this);
  }
  void wake_deferred() override {
    wake_deferred_ = false;
    if (writer_waiting_) notify(pop_event_, writer_waiting_);
    if (reader_waiting_) notify(push_event_, reader_waiting_);
  }

  static void notify(sc_core::sc_event& ev, bool& flag) {
    flag = false;
    ev.notify(sc_core::SC_ZERO_TIME);
  }

  // Cold: names, events, what a deadlock report reads; first because the
  // counters below are made from stats_.
  std::string path_;
  StatGroup stats_;
  sc_core::sc_event push_event_, pop_event_;
  Tick close_time_ = 0;
  Tick writer_blocked_at_ = 0, reader_blocked_at_ = 0;  // local time when it blocked

  // What push() and take() touch on every item, from a line's start: the
  // positions, times and timing in the first line (the rules' own fields),
  // the ring, the sides and the flags in the second, then the counters
  // (next to each other in stats_'s arena) and the occupancy accounting.
  alignas(64) FifoTiming<Slot> q_;
  LocalClock* writer_ = nullptr;
  LocalClock* reader_ = nullptr;
  // Writes and reads until the next account() (the ring holds two batches).
  size_t until_account_ = kAccountBatch;
  bool closed_ = false;
  bool writer_waiting_ = false, reader_waiting_ = false;
  // The limit a writer paused in when_level_at_most_search waits for; it
  // still needs a read while more items than that are unread (a read has
  // not yet woken it: the flag alone would be stale).
  static constexpr uint64_t kNotPaused = ~uint64_t{0};
  uint64_t paused_at_most_ = kNotPaused;
  bool writer_needs_a_read() const { return q_.unread() > paused_at_most_; }
  bool wake_deferred_ = false;  // in DeferredWakes' list
  // Windows (stat_windows.h) are on or off for every counter made while the
  // platform is built: one flag for the counters of a write or read
  // (Counter::add).
  const bool windowed_ = StatRegistry::instance().windows_on();
  // In the order they are made (the report lists them by name): in
  // stats_'s arena (32 bytes each) the four that every write and read
  // update fill two lines; with `rejected` third (rarely counted) they
  // took three.
  Counter& pushes_;
  Counter& pops_;
  Counter& writer_blocked_;
  Counter& reader_starved_;
  Counter& rejected_;
  LevelHistogram& occupancy_;
  FifoOccupancy<Slot> occ_;
};

}  // namespace edflow::sim
