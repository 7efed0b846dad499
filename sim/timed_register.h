// A register written by one process and read by another, each on its own
// local time: a configuration register the firmware (PS) writes and a PE
// reads, or a status register a PE writes and the firmware polls.
//
// read(t) returns the value of the last write before t. It is exact
// whatever the kernel's interleaving: if the writer could still write
// before t (its horizon is below t), the reader waits for it. A write at t
// takes effect for reads after t, as a register clocked at t would.
#pragma once
#include <deque>
#include <string>
#include <utility>

#include "sim/local_clock.h"
#include "sim/trace_hub.h"
#include "sim/time.h"

namespace edflow::sim {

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

  // Writes at t (t must not go back: writes from one process are in order).
  void write(T v, Tick t) {
    trace_value(name_, t, static_cast<uint64_t>(v));
    if (!reader_) {
      value_ = v;
      return;
    }
    if (!pending_.empty() && t < pending_.back().first) t = pending_.back().first;
    pending_.emplace_back(t, v);
    const Tick h = reader_->horizon();
    while (!pending_.empty() && pending_.front().first < h) {  // reads come at >= h
      value_ = pending_.front().second;
      pending_.pop_front();
    }
  }

  T read(Tick t) {
    // The reader acts at t: saying so first lets a writer that waits for
    // the reader's horizon (the firmware polling a status) go on.
    if (reader_) reader_->advance_to(t);
    while (writer_ && !writer_->finished() && writer_->horizon() < t)
      writer_->wait_for_horizon();
    while (!pending_.empty() && pending_.front().first < t) {
      value_ = pending_.front().second;
      pending_.pop_front();
    }
    return value_;
  }

  // The latest value written, ignoring time (for end-of-run reports).
  T last() const { return pending_.empty() ? value_ : pending_.back().second; }

 private:
  std::string name_;
  T value_;
  std::deque<std::pair<Tick, T>> pending_;
  LocalClock* writer_ = nullptr;
  LocalClock* reader_ = nullptr;
};

}  // namespace edflow::sim
