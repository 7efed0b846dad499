// A register written by one process and read by another, each on its own
// local time: a configuration register the firmware (PS) writes and a PE
// reads, or a status register a PE writes and the firmware polls.
//
// read(t) returns the value of the last write before t. It is exact
// whatever the kernel's interleaving: if the writer could still write
// before t (its horizon is below t), the reader waits for it. A write at t
// takes effect for reads after t, as a register clocked at t would.
//
// An observer (optional) learns each write and the first read that
// returned its value: when a configuration write reached the PL and when
// a PE first used it (models/bus/register_write_log.h). Without one a read
// pays a single null test.
#pragma once
#include <cstdint>
#include <deque>
#include <string>
#include <utility>

#include "sim/local_clock.h"
#include "sim/trace_hub.h"
#include "sim/time.h"

namespace edflow::sim {

inline constexpr uint64_t kNoItem = ~uint64_t{0};  // a read not made for an item

class RegisterObserver {
 public:
  virtual ~RegisterObserver() = default;
  // Write number n (from 1) of value v, taking effect at t.
  virtual void written(uint64_t n, uint64_t v, Tick t) = 0;
  // The first read that returned write n's value: at t, for item `item`
  // (kNoItem if the reader named none). A write overwritten before any
  // read is never reported here.
  virtual void first_read(uint64_t n, Tick t, uint64_t item) = 0;
};

template <class T>
class TimedRegister {
 public:
  TimedRegister(std::string name, T reset) : name_(std::move(name)), value_(reset) {}

  void bind_writer(LocalClock& writer) { writer_ = &writer; }
  // The process that reads it: history older than its horizon is dropped,
  // so a register written on every event stays small. Without a reader
  // only the latest value is kept.
  void bind_reader(LocalClock& reader) { reader_ = &reader; }
  const std::string& name() const { return name_; }
  // Observes the writes and their first reads; only with a reader bound
  // (a register nobody reads has no first use).
  void observe(RegisterObserver* o) { observer_ = o; }

  // Writes at t (t must not go back: writes from one process are in order).
  void write(T v, Tick t) {
    trace_value(name_, t, static_cast<uint64_t>(v));
    if (!reader_) {  // a status register written on every event: nothing more
      value_ = v;
      return;
    }
    if (!pending_.empty() && t < pending_.back().t) t = pending_.back().t;
    ++writes_;
    if (observer_) observer_->written(writes_, static_cast<uint64_t>(v), t);
    pending_.push_back({t, v, writes_});
    const Tick h = reader_->horizon();
    while (!pending_.empty() && pending_.front().t < h) apply_front();  // reads come at >= h
  }

  // `item`: the item (event index) the reader reads it for, for the observer.
  T read(Tick t, uint64_t item = kNoItem) {
    // The reader acts at t: saying so first lets a writer that waits for
    // the reader's horizon (the firmware polling a status) go on.
    if (reader_) reader_->advance_to(t);
    while (writer_ && !writer_->finished() && writer_->horizon() < t)
      writer_->wait_for_horizon();
    while (!pending_.empty() && pending_.front().t < t) apply_front();
    if (observer_ && value_no_ != read_no_) [[unlikely]] {
      read_no_ = value_no_;
      observer_->first_read(value_no_, t, item);
    }
    return value_;
  }

  // The latest value written, ignoring time (for end-of-run reports).
  T last() const { return pending_.empty() ? value_ : pending_.back().v; }

 private:
  struct Pending {
    Tick t;
    T v;
    uint64_t no;  // the write's number
  };
  void apply_front() {
    value_ = pending_.front().v;
    value_no_ = pending_.front().no;
    pending_.pop_front();
  }

  std::string name_;
  T value_;
  std::deque<Pending> pending_;
  uint64_t writes_ = 0;    // writes so far
  uint64_t value_no_ = 0;  // the write value_ holds (0: the reset value)
  uint64_t read_no_ = 0;   // the write the last read returned
  RegisterObserver* observer_ = nullptr;
  LocalClock* writer_ = nullptr;
  LocalClock* reader_ = nullptr;
};

}  // namespace edflow::sim
