// A FIFO's occupancy over time from its write and read times (a
// FifoTiming's ring): writes and reads merged in time order (reads first
// at equal times, never an item's read before its write), the time at
// each level into a LevelHistogram, the first time it was full. No kernel:
// the SystemC channel (sim/timed_fifo.h) says when a side's pending times
// may go in (the other side's horizon), the re-timer applies them as its
// items go.
//
// The times not added yet are those of items [next_write, pushed)
// (written) and [next_read, popped) (read), still in their slots: a slot's
// times are overwritten only by the item a ring's size later (batch()).
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "sim/fifo_timing.h"
#include "sim/first_occurrence.h"
#include "sim/level_observer.h"
#include "sim/stats.h"

namespace edflow::sim {

template <class Slot>
class FifoOccupancy {
 public:
  // owner and observer: what an observer is told (observer may be null,
  // and set later: it is read through the pointer).
  FifoOccupancy(LevelHistogram& hist, FirstOccurrence& first_full, const FifoBase* owner,
                LevelObserver* const* observer)
      : hist_(hist), first_full_(first_full), owner_(owner), observer_(observer) {}

  size_t level() const { return level_; }
  Tick time() const { return acct_time_; }
  uint64_t& next_write() { return acct_w_; }
  uint64_t& next_read() { return acct_r_; }

  // While both sides have times pending the earlier goes in, whatever the
  // horizons (each side's later times are not earlier). The level, the
  // time and the positions are kept in locals: the histogram's stores are
  // of the same type as the FIFO's counters, so with members the compiler
  // reloaded them all after every store.
  void merge(const FifoTiming<Slot>& q) {
    if (*observer_) [[unlikely]] return merge_observed(q);
    const Slot* ring = q.ring();
    const uint64_t mask = q.mask(), nw = q.pushed(), nr = q.popped();
    uint64_t iw = acct_w_, ir = acct_r_;
    size_t level = level_;
    const size_t full = q.depth();
    Tick at = acct_time_;
    // The next write and read time are kept, and only the one that went
    // in is loaded again: with both loaded (and the earlier chosen) on
    // every step the loop was ~20 instructions per time, two per hop.
    if (iw < nw && ir < nr) {
      Tick tw = ring[iw & mask].written, tr = ring[ir & mask].read;
      for (;;) {
        // Reads first at equal times, but never an item's read before its
        // write (a FIFO of latency 0 reads an item at its write time).
        if (tr <= tw && ir < iw) {
          hist_.add(level, tr - at);
          at = tr;
          --level;
          if (++ir == nr) break;
          tr = ring[ir & mask].read;
        } else {
          hist_.add(level, tw - at);
          at = tw;
          if (++level == full) [[unlikely]] first_full_.note(tw, iw);
          if (++iw == nw) break;
          tw = ring[iw & mask].written;
        }
      }
    }
    acct_w_ = iw;
    acct_r_ = ir;
    level_ = level;
    acct_time_ = at;
  }

  // The next pending write (a write's index is next_write() while it is
  // applied) or read goes in; the caller advances the position.
  void apply(const FifoTiming<Slot>& q, Tick t, bool write) {
    hist_.add(level_, t - acct_time_);
    acct_time_ = t;
    if (!write) --level_;
    else if (++level_ == q.depth()) [[unlikely]] first_full_.note(t, acct_w_);
    if (*observer_) [[unlikely]] (*observer_)->level(*owner_, t, level_);
  }

  // Everything pending goes in (the run is over, or every later time of
  // both sides is known to be later), then the time up to `end` at the
  // level reached.
  void apply_all(const FifoTiming<Slot>& q) {
    merge(q);
    for (; acct_r_ < q.popped(); ++acct_r_) apply(q, q.slot(acct_r_).read, false);
    for (; acct_w_ < q.pushed(); ++acct_w_) apply(q, q.slot(acct_w_).written, true);
  }
  void finish(const FifoTiming<Slot>& q, Tick end) {
    apply_all(q);
    if (end > acct_time_) hist_.add(level_, end - acct_time_);
    acct_time_ = std::max(acct_time_, end);
  }

  // Writes and reads until the next account: `most`, or fewer when the
  // times pending on one side would otherwise be overwritten first (a
  // write overwrites the write time of the item a ring's size before it, a
  // read that item's read time). After an account one side has none
  // pending and the other p <= depth; k more items leave at most p + k - 1
  // pending before the k-th, which must stay below the ring's size. When p
  // is the ring's size (a depth that is a power of two, >= the ring's
  // minimum) the FIFO is full of pending writes or empty after pending
  // reads, so the next item is of the other side and safe: at least one
  // more.
  size_t batch(const FifoTiming<Slot>& q, size_t most) const {
    const uint64_t pending = std::max(q.pushed() - acct_w_, q.popped() - acct_r_);
    const uint64_t room = q.ring_size() - pending;
    return static_cast<size_t>(std::clamp<uint64_t>(room, 1, most));
  }

 private:
  // merge() one time at a time, each told to the observer.
  [[gnu::noinline]] void merge_observed(const FifoTiming<Slot>& q) {
    while (acct_w_ < q.pushed() && acct_r_ < q.popped()) {
      const Tick tw = q.slot(acct_w_).written, tr = q.slot(acct_r_).read;
      if (tr <= tw && acct_r_ < acct_w_) {
        apply(q, tr, false);
        ++acct_r_;
      } else {
        apply(q, tw, true);
        ++acct_w_;
      }
    }
  }

  LevelHistogram& hist_;
  FirstOccurrence& first_full_;
  const FifoBase* owner_;
  LevelObserver* const* observer_;
  size_t level_ = 0;
  Tick acct_time_ = 0;
  uint64_t acct_w_ = 0, acct_r_ = 0;  // the first write and read not yet in the histogram
};

}  // namespace edflow::sim
