// Counts per window of simulated time: what power over time is built from.
//
// PEs run ahead of the kernel on their own local time (temporal decoupling),
// so "the counters at kernel time T" is not the activity up to T. Instead a
// counter that knows the simulated time of the action it counts (a PE's
// accepted item, a FIFO's write or read, a register access) adds each
// increment to the window that time falls in: the buckets depend only on the
// model's timing, never on how far a process ran ahead, so they are the same
// with and without decoupling. Off unless enabled before elaboration
// (StatRegistry::enable_windows); then one bucket bump per increment, and an
// allocation only when a counter enters a new window.
#pragma once
#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "sim/power_decl.h"
#include "sim/time.h"

namespace edflow::sim {

struct WindowSpec {
  Tick length = 0;                // 0: off
  std::set<std::string> names;    // counter names to bucket (for example the ones power reads)
  uint64_t max_windows = 100000;  // bounds the memory; a run past it is an error for its user
};

// One counter's increments by window: (window index, count), ascending,
// only the windows it was incremented in.
class WindowedCount {
 public:
  WindowedCount(Tick length, uint64_t max_windows) : length_(length), max_windows_(max_windows) {}
  void add(Tick t, uint64_t n) {
    const uint64_t w = t / length_;
    if (w >= max_windows_) {
      overflow_ = true;
      return;
    }
    if (!buckets_.empty() && buckets_.back().first == w) buckets_.back().second += n;
    else add_slow(w, n);
  }
  const std::vector<std::pair<uint64_t, uint64_t>>& buckets() const { return buckets_; }
  bool overflow() const { return overflow_; }

 private:
  void add_slow(uint64_t w, uint64_t n);  // a new window, or one before the last (rare)
  Tick length_;
  uint64_t max_windows_;
  bool overflow_ = false;
  std::vector<std::pair<uint64_t, uint64_t>> buckets_;
};

// A copy of every bucketed counter, made at the end of a run: it outlives the
// model's statistics groups.
struct WindowedStats {
  struct Counter {
    std::string name;
    std::vector<std::pair<uint64_t, uint64_t>> buckets;
  };
  struct Group {
    std::string path;
    std::vector<Counter> counters;
    PowerDecl power;  // what its counters cost (StatGroup::declare_power)
  };
  Tick length = 0;
  uint64_t max_windows = 0;
  bool overflow = false;  // some action fell at or past max_windows windows
  std::vector<Group> groups;
};

}  // namespace edflow::sim
