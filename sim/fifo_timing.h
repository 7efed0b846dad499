// The time-stamped FIFO rules, without a kernel: a ring of the write and
// read times of the last items of a bounded FIFO of depth D, and what
// follows from them. Item n is written at
//     w_n = max(t_writer, r_{n-D} + free_latency, w_{n-1})
// (the slot it needs was freed when item n-D was read) and read at
//     r_n = max(t_reader, w_n + latency, r_{n-1}).
// The blocking SystemC channel (sim/timed_fifo.h) and the re-timer
// (retime/) both time their items with this class; it decides nothing
// about waiting, which is its drivers' business.
//
// Slot holds at least `Tick written, read`; the channel keeps its item in
// the same slot (one cache line per item).
#pragma once
#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sim/tick.h"

namespace edflow::sim {

struct TimesOnly {
  Tick written = 0;
  Tick read = 0;
};

template <class Slot>
class FifoTiming {
 public:
  // min_ring: slots kept at least (the occupancy accounting reads the
  // times of items up to a batch back, sim/fifo_occupancy.h).
  FifoTiming(size_t depth, Tick latency, Tick free_latency, size_t min_ring)
      : depth_(depth),
        mask_(std::bit_ceil(std::max(depth, min_ring)) - 1),
        latency_(latency),
        free_latency_(free_latency),
        ring_(mask_ + 1) {}

  size_t depth() const { return depth_; }
  Tick latency() const { return latency_; }
  Tick free_latency() const { return free_latency_; }
  size_t ring_size() const { return ring_.size(); }
  uint64_t pushed() const { return n_push_; }
  uint64_t popped() const { return n_pop_; }
  Tick last_push() const { return last_push_; }
  Tick last_pop() const { return last_pop_; }
  // Where they are kept (the time of a counter's action, sim/stats.h).
  const Tick* last_push_at() const { return &last_push_; }
  const Tick* last_pop_at() const { return &last_pop_; }
  uint64_t unread() const { return n_push_ - n_pop_; }
  // Every slot holds an unread item: a write must wait for a read.
  bool full() const { return n_push_ >= n_pop_ + depth_; }

  Slot& slot(uint64_t n) { return ring_[n & mask_]; }
  const Slot& slot(uint64_t n) const { return ring_[n & mask_]; }
  const Slot* ring() const { return ring_.data(); }
  uint64_t mask() const { return mask_; }

  // The earliest time from t on at which the next write's slot is free: its
  // last occupant, item pushed() - depth, was read free_latency before. Read
  // times only go up, so when even the latest read is that far before t the
  // occupant's own read time (last touched depth items ago) is not loaded.
  Tick slot_free_from(Tick t) const {
    if (n_push_ < depth_ || last_pop_ + free_latency_ <= t) return t;
    return std::max(t, slot(n_push_ - depth_).read + free_latency_);
  }
  // w_n for a writer at t (not full()).
  Tick write_time(Tick t) const { return slot_free_from(std::max(t, last_push_)); }
  // Writes the next item at w; returns its slot.
  Slot& write(Tick w) {
    Slot& s = slot(n_push_);
    s.written = w;
    last_push_ = w;
    ++n_push_;
    return s;
  }

  // r_n of the next unread item for a reader at t (unread() > 0).
  Tick read_time(Tick t) const { return std::max({t, slot(n_pop_).written + latency_, last_pop_}); }
  // Reads the next item at r; returns its slot.
  Slot& read(Tick r) {
    Slot& s = slot(n_pop_);
    s.read = r;
    last_pop_ = r;
    ++n_pop_;
    return s;
  }
  // Items [popped(), n) were read, the last at `last` (their slots' read
  // times already set): a batch of reads done in the caller's locals.
  void commit_reads(uint64_t n, Tick last) {
    n_pop_ = n;
    last_pop_ = last;
  }

  // When the next unread item is readable.
  Tick next_readable() const { return slot(n_pop_).written + latency_; }

  // Unread items written at or before t (write times are monotone).
  size_t count_written_by(Tick t) const {
    uint64_t lo = n_pop_, hi = n_push_;
    while (lo < hi) {
      const uint64_t mid = lo + (hi - lo) / 2;
      if (slot(mid).written <= t) lo = mid + 1; else hi = mid;
    }
    return static_cast<size_t>(lo - n_pop_);
  }

  // Index of the first read item whose read time is after t (reads are
  // monotone; only the last depth reads are still in the ring). The reads
  // after t are the newest few, if any: probed from the newest back in
  // doubling steps (recent slots, in the cache), then bisected.
  uint64_t first_read_after(Tick t) const {
    if (last_pop_ <= t) return n_pop_;
    uint64_t lo = n_push_ > depth_ ? n_push_ - depth_ : 0, hi = n_pop_;
    for (uint64_t step = 1; lo < hi; step *= 2) {  // items [hi, n_pop_) were read after t
      const uint64_t probe = hi - std::min(step, hi - lo);
      if (slot(probe).read <= t) {
        lo = probe + 1;
        break;
      }
      hi = probe;
    }
    while (lo < hi) {
      const uint64_t mid = lo + (hi - lo) / 2;
      if (slot(mid).read <= t) lo = mid + 1; else hi = mid;
    }
    return lo;
  }

  // Writer side, at t (not before the last write), with every read up to t
  // known: the items in the FIFO at t, the unread ones plus those read
  // after t.
  size_t level_at(Tick t) const {
    return static_cast<size_t>(n_push_ - n_pop_ + (n_pop_ - first_read_after(t)));
  }

  // With fewer than n unread, whether at least n items are in the FIFO at t
  // (not before the last write) is decided by one read time, whatever
  // reads are still to come: item pushed() - n's (see TimedFifo).
  bool at_least_without_more_reads(size_t n, Tick t) const {
    return n <= n_push_ && n <= depth_ && slot(n_push_ - n).read > t;
  }

  // The first time from `from` on (not before the last write) at which at
  // most `limit` items are in the FIFO, given unread() <= limit (a
  // programmable full flag; with more unread, reads must come first).
  Tick level_at_most_from(size_t limit, Tick from) const {
    if (limit >= depth_) return from;
    const uint64_t allowed = limit - unread();  // reads still allowed after the time found
    // Reads only go up: once the latest is by `from`, so is the one needed
    // (which sits ~limit reads back in the ring, cold in the cache).
    if (n_pop_ <= allowed || last_pop_ <= from) return from;
    return std::max(from, slot(n_pop_ - allowed - 1).read);
  }

 private:
  // What a write and a read touch, first (the channel puts this class at
  // a line's start).
  uint64_t n_push_ = 0, n_pop_ = 0;
  Tick last_push_ = 0, last_pop_ = 0;
  size_t depth_;
  // Item n in slot n & mask_: the ring is the depth rounded up to a power of
  // two, so finding a slot is a mask, not a division (several per item).
  // Slots beyond the depth only hold items already read.
  uint64_t mask_;
  Tick latency_;
  Tick free_latency_;
  std::vector<Slot> ring_;
};

}  // namespace edflow::sim
