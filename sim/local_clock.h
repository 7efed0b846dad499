// The local time of one simulated process, with temporal decoupling.
//
// A process (a PE's thread) may run ahead of the SystemC kernel on its own
// local time and only synchronises when it is more than a quantum ahead
// (tlm_utils::tlm_quantumkeeper). Its local time is also its *horizon*: a
// promise that it will never again act on a FIFO at an earlier time. Other
// processes use the horizon to answer time-dependent questions ("is the FIFO
// full at t?") exactly, whatever the kernel's interleaving: this is the
// conservative-synchronisation half of the smart-FIFO scheme.
#pragma once
#include <string>

#include <systemc>
#include <tlm>

#include "sim/deferred_wakes.h"
#include "sim/time.h"

namespace edflow::sim {

// Something a blocked process waits for, that can say the earliest time it
// could arrive (a FIFO: its producer's horizon plus the FIFO latency).
class ArrivalBound {
 public:
  virtual ~ArrivalBound() = default;
  virtual Tick earliest_arrival(int depth) const = 0;
};

class LocalClock {
 public:
  explicit LocalClock(std::string owner) : owner_(std::move(owner)) {}

  const std::string& owner() const { return owner_; }
  Tick now() const { return now_; }
  // The quantumkeeper's next sync point: a batch of items that stays below
  // it needs no sync (Pe::accept_run).
  Tick next_sync() const { return next_sync_; }

  // The earliest time this process can act again. While it is blocked
  // reading an empty FIFO it cannot act before that FIFO's next item
  // arrives, which lets a producer that feeds it along another path decide
  // time-dependent questions without waiting for it (lookahead).
  Tick horizon(int depth = 0) const {
    if (awaiting_ && depth < kMaxLookaheadDepth) {
      const Tick a = awaiting_->earliest_arrival(depth + 1);
      return a > now_ ? a : now_;
    }
    return now_;
  }
  // Waiting for a (non-null) may raise the horizon: that is progress.
  void set_awaiting(const ArrivalBound* a) {
    awaiting_ = a;
    if (a) signal_progress();
  }

  // Moves local time forward (never back) and lets waiters see the progress.
  void advance_to(Tick t) {
    if (t > now_) {
      now_ = t;
      signal_progress();
    }
  }
  // advance_to(t), then maybe_sync(), with every call in tail position:
  // the common case (no waiter, before the sync point) needs no registers
  // saved (Pe::retire_after, once per PE and item).
  void advance_and_sync(Tick t) {
    if (t > now_) {
      now_ = t;
      if (progress_wanted_) [[unlikely]] return notify_and_sync();
    }
    if (now_ >= next_sync_) [[unlikely]] return sync_now();
  }

  // Called when the process is done: its horizon becomes infinite.
  void finish() {
    DeferredWakes::flush();
    now_ = kNever;
    finished_ = true;
    signal_progress();
  }
  bool finished() const { return finished_; }

  // Yields to the kernel once local time reaches the next quantum boundary.
  // A process may lag behind the kernel after it was blocked; then there is
  // nothing to wait for. This is tlm_utils::tlm_quantumkeeper's set(),
  // need_sync() and sync() (wait out the local offset, then the next sync
  // point is the kernel's time plus the global quantum's remainder), with
  // the sync point kept here so that the common case, local time still
  // before it, asks the kernel nothing: the quantumkeeper read
  // sc_time_stamp() on every item.
  void maybe_sync() {
    if (now_ < next_sync_) [[likely]] return;  // need_sync() would say no: now_ - k + k < next_sync_
    sync_now();
  }
  // Out of line: inlined into a PE's item loop, its calls made the loop
  // save and restore registers on every item.
  [[gnu::noinline]] void sync_now() {
    const Tick k = kernel_now();
    if (now_ <= k) return;
    DeferredWakes::yielding();
    sc_core::wait(to_sc_time(now_ - k));
    next_sync_ = kernel_now() + tlm::tlm_global_quantum::instance().compute_local_quantum().value();
  }

  // Blocks the calling process until this clock's owner makes progress
  // (advances its time or acts on one of its FIFOs), or gives up after a
  // kernel-time timeout; answers are exact either way (the caller
  // re-asks), the timeout only keeps chains of
  // lookahead live: a rise of this horizon through the FIFO it awaits (its
  // writer's progress, or the writer's writer's) signals no event here.
  // 100 us, not 1 us: while a process computes far ahead (a dense block
  // match: ~1 ms of local time before it syncs) the kernel has nothing
  // else due, so each waiter's timeout was one thread switch per kernel
  // microsecond (dense stream: 4 waiters, ~150 k polls each over its
  // 150 ms). Waiting longer delays no answer in simulated time: the times
  // come from the FIFO formulas and horizons, never from the kernel's.
  void wait_for_horizon() {
    progress_wanted_ = true;
    DeferredWakes::yielding();
    sc_core::wait(sc_core::sc_time(100, sc_core::SC_US), progress_);
  }
  void signal_progress() {
    if (progress_wanted_) [[unlikely]] notify_progress();
  }

 private:
  [[gnu::noinline]] void notify_progress() {
    progress_wanted_ = false;
    progress_.notify(sc_core::SC_ZERO_TIME);
  }
  [[gnu::noinline]] void notify_and_sync() {
    notify_progress();
    maybe_sync();
  }
  static constexpr int kMaxLookaheadDepth = 256;
  // What every item reads (advance_to, maybe_sync, horizon, signal_progress)
  // first, in one line; the event (~100 bytes) after them.
  Tick now_ = 0;
  Tick next_sync_ = 0;  // the quantumkeeper's next sync point; 0 until the first sync
  const ArrivalBound* awaiting_ = nullptr;
  bool finished_ = false;
  bool progress_wanted_ = false;
  std::string owner_;
  sc_core::sc_event progress_;
};

}  // namespace edflow::sim
