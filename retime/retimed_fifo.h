// A FIFO of the re-timer: the time-stamped rules (sim/fifo_timing.h) and
// the occupancy accounting (sim/fifo_occupancy.h) that the SystemC channel
// uses, with the counters its report shows. Its driver runs the writer and
// the reader in item order, so neither ever waits: each side's later
// times are known to be no earlier than its last (the horizons of
// sim/timed_fifo.h are the last write and read here).
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "sim/fifo_occupancy.h"
#include "sim/fifo_timing.h"

namespace edflow::retime {

template <class Slot>
class RetimedFifo {
 public:
  RetimedFifo(size_t depth, sim::Tick latency, sim::Tick free_latency)
      : q(depth, latency, free_latency, kMinRing),
        hist_(depth, static_cast<double>(sim::kPsPerUs)),
        occ_(hist_, first_full_, nullptr, &kNoObserver) {}

  sim::FifoTiming<Slot> q;
  sim::Tick writer_blocked = 0;  // the writer's waits for room (when this side re-times it)
  uint64_t rejected = 0;         // non-blocking writes refused (the writer counts them)

  // Writes the next item at w (the caller applied the write rule).
  Slot& write(sim::Tick w) {
    Slot& s = q.write(w);
    tick();
    return s;
  }
  // A blocking write wanted at `want` (the FIFO not full): its time.
  sim::Tick write_blocking(sim::Tick want) {
    const sim::Tick w = q.write_time(want);
    writer_blocked += w - want;
    write(w);
    return w;
  }
  // Reads the next item (one is unread) for a reader at t: its time.
  sim::Tick read(sim::Tick t) {
    const sim::Tick r = q.read_time(t);
    reader_starved_ += r - t;
    q.read(r);
    tick();
    return r;
  }

  // The report's entry (sim/report.cpp fifo_json) after the run's end.
  nlohmann::json report(sim::Tick end, sim::Tick writer_blocked_time, const std::string& writer,
                        const std::string& reader) {
    occ_.finish(q, end);
    nlohmann::json occ;
    hist_.to_json({"occupancy", "items", "fill level over simulated time"}, occ);
    return {{"depth", q.depth()},
            {"writer", writer},
            {"reader", reader},
            {"occupancy", occ},
            {"first_full", first_full_.to_json("write_index")},
            {"pushes", q.pushed()},
            {"rejected", rejected},
            {"writer_blocked_time", writer_blocked_time},
            {"reader_starved_time", reader_starved_}};
  }

 private:
  // The accounting every kBatch writes and reads (TimedFifo's batches; any
  // batching gives the same histogram): a side's pending times go in once
  // the other side's last time is past them. Due when the writes and reads
  // so far reach account_at_: a compare of counters the write or read just
  // loaded, where a countdown was one more store per item (a step's ~30
  // stores are what bounds the re-timer, docs/performance.md).
  void tick() {
    if (q.pushed() + q.popped() != account_at_) [[likely]] return;
    occ_.merge(q);
    uint64_t& r = occ_.next_read();
    for (; r < q.popped() && q.slot(r).read <= q.last_push(); ++r) occ_.apply(q, q.slot(r).read, false);
    uint64_t& w = occ_.next_write();
    for (; w < q.pushed() && q.slot(w).written < q.last_pop(); ++w) occ_.apply(q, q.slot(w).written, true);
    account_at_ = q.pushed() + q.popped() + occ_.batch(q, kBatch);
  }
  static constexpr size_t kBatch = 64;
  static constexpr size_t kMinRing = 2 * kBatch;
  static inline sim::LevelObserver* const kNoObserver = nullptr;
  sim::LevelHistogram hist_;
  sim::FirstOccurrence first_full_;
  sim::FifoOccupancy<Slot> occ_;
  sim::Tick reader_starved_ = 0;
  uint64_t account_at_ = kBatch;
};

}  // namespace edflow::retime
