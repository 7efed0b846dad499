// Statistics: named objects with a unit and a description, grouped by the
// hierarchical name of the block they belong to (STYLE.md 8), and one
// dumper for all of them.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "sim/stat_windows.h"
#include "sim/time.h"
#include "sim/value_counts.h"

namespace edflow::sim {

struct StatInfo {
  std::string name;
  std::string unit;
  std::string desc;
};

// A statistic's value. Its name, unit and description are kept by its
// group (StatGroup::Entry), not in the object: the objects are updated on
// every item of every PE and FIFO, and with the strings in front the value
// sat in a second cache line of its own allocation.
class Stat {
 public:
  virtual ~Stat() = default;
  virtual void to_json(const StatInfo& info, nlohmann::json& out) const = 0;
};

// A count of actions. `when`, if given, points at the simulated time of the
// action being counted (its owner keeps it current); with windows (given
// by its group when enabled, stat_windows.h) each increment is also added
// to that time's window.
class Counter : public Stat {
 public:
  Counter(const Tick* when, std::unique_ptr<WindowedCount> windows)
      : windows_(std::move(windows)), when_(when) {}
  void operator+=(uint64_t n) {
    value_ += n;
    if (windows_) windows_->add(*when_, n);
  }
  void operator++() { *this += 1; }
  // The same for an owner that knows whether windows were on when its
  // counters were made (StatRegistry::windows_on()): without them a plain
  // add. An owner updating several counters in one place (a PE's item, a
  // FIFO's write or read) so tests its one flag once, where each counter's
  // own test of its windows pointer was ~3 instructions.
  void add(uint64_t n, bool windows_on) {
    if (windows_on) [[unlikely]]
      *this += n;
    else
      value_ += n;
  }
  uint64_t value() const { return value_; }
  const WindowedCount* windows() const { return windows_.get(); }
  void to_json(const StatInfo& info, nlohmann::json& out) const override;

 private:
  // What every increment reads first, next to each other (32 bytes with
  // the vtable pointer: two counters per cache line).
  uint64_t value_ = 0;
  std::unique_ptr<WindowedCount> windows_;
  const Tick* when_;
};

// A distribution of integer samples (ticks, counts) with exact per-value
// counts, so percentiles are exact. Reported values are raw / scale (for
// example ticks / clock period = cycles). The number of samples and the
// least and greatest are read from the counts when reported, not kept up
// to date per sample (every PE samples twice per item), and so is the sum
// for the mean: the sum of the samples is that of value times count.
// Aligned to a line: what a sample reads (GridValueCounts::add_fast, the
// array's pointer and size and the grid test) is then in one line, where
// in a PE's arena after its counters it straddled two.
class alignas(64) Distribution : public Stat {
 public:
  explicit Distribution(double scale) : scale_(scale) {}
  void sample(uint64_t v) { values_.add(v); }
  // sample()'s fast half (GridValueCounts::add_fast): false if v is not
  // counted yet, and sample(v) must count it.
  bool sample_fast(uint64_t v) { return values_.add_fast(v); }
  uint64_t count() const { return values_.total(); }
  double mean() const { return mean_of(count()); }
  double min() const { return values_.min() / scale_; }  // 0 if empty
  double max() const { return values_.max() / scale_; }
  double percentile(double q) const;
  // The per-value counts, sorted by value (values in reported units).
  std::vector<std::pair<double, uint64_t>> histogram() const;
  void to_json(const StatInfo& info, nlohmann::json& out) const override;

 private:
  double mean_of(uint64_t count) const {
    return count ? static_cast<double>(sum()) / count / scale_ : 0.0;
  }
  // The sum of the samples (modulo 2^128, as a running sum would be): per
  // sample it was a 128-bit add to memory, two per PE and item.
  unsigned __int128 sum() const {
    unsigned __int128 s = 0;
    values_.for_each([&](uint64_t v, uint64_t n) { s += static_cast<unsigned __int128>(v) * n; });
    return s;
  }
  GridValueCounts values_;
  double scale_;
};

// Time spent at each level of an occupancy (a FIFO's fill level): time
// weighted, so the mean is the time average. The total time and the
// highest level held for a while are read from the times per level when
// reported: add() runs for every FIFO write and read, and keeping them up
// to date there was half its instructions.
class LevelHistogram : public Stat {
 public:
  LevelHistogram(size_t max_level, double tick_scale)
      : time_at_(max_level + 1, 0), tick_scale_(tick_scale) {}
  void add(size_t level, Tick duration) { time_at_[level] += duration; }
  void note_level(size_t level) { if (level > max_noted_) max_noted_ = level; }
  size_t max_level() const { return time_at_.size() - 1; }
  // The highest level held for a nonzero time, or noted.
  size_t max_seen() const;
  Tick total_time() const;
  Tick time_at(size_t level) const { return time_at_[level]; }
  double mean() const;
  void to_json(const StatInfo& info, nlohmann::json& out) const override;

 private:
  std::vector<Tick> time_at_;
  size_t max_noted_ = 0;
  double tick_scale_;
};

// Memory for one group's statistics, handed out in creation order from
// chunks that never move (their owners keep references). A PE's counters
// and distributions, made one after the other, so share a few cache lines
// instead of taking one or two each in separate heap allocations.
class StatArena {
 public:
  StatArena() = default;
  StatArena(const StatArena&) = delete;
  StatArena& operator=(const StatArena&) = delete;
  // Frees the memory; the objects in it must have been destroyed.
  ~StatArena();
  void* allocate(size_t size, size_t align);

 private:
  static constexpr size_t kChunk = 1024;
  std::vector<std::pair<void*, size_t>> chunks_;  // (start, size)
  size_t used_ = 0;                               // bytes used of the last chunk
};

// The statistics of one block, under its hierarchical name. `when`: the
// time of the action its counters count, by default (a PE's accepted item).
class StatGroup {
 public:
  struct Entry {
    StatInfo info;
    Stat* stat;  // in arena_
  };

  explicit StatGroup(std::string path, const Tick* when = nullptr);
  ~StatGroup();
  StatGroup(const StatGroup&) = delete;
  StatGroup& operator=(const StatGroup&) = delete;

  const std::string& path() const { return path_; }
  Counter& counter(std::string name, std::string unit, std::string desc);
  // A counter whose actions happen at another time than the group's.
  Counter& counter(std::string name, std::string unit, std::string desc, const Tick* when);
  Distribution& distribution(std::string name, std::string unit, std::string desc,
                             double scale = 1.0);
  LevelHistogram& level_histogram(std::string name, std::string desc, size_t max_level,
                                  double tick_scale);
  // A statistic of another kind (a Stat made from args), in the same arena.
  template <class S, class... Args>
  S& make(std::string name, std::string unit, std::string desc, Args&&... args) {
    return add<S>({std::move(name), std::move(unit), std::move(desc)}, std::forward<Args>(args)...);
  }
  // In creation order: the order of the report.
  const std::vector<Entry>& stats() const { return stats_; }
  const Stat* find(const std::string& name) const;
  // What its counters cost in power, declared by the block that owns it
  // where it is built (sim/power_decl.h); once.
  void declare_power(PowerDecl d);
  const PowerDecl& power() const { return power_; }
  void to_json(nlohmann::json& out) const;
  // One of its statistics (s must be in this group), as in to_json.
  void to_json(const Stat& s, nlohmann::json& out) const;

 private:
  template <class S, class... Args>
  S& add(StatInfo info, Args&&... args) {
    check_new(info.name);
    S* s = new (arena_.allocate(sizeof(S), alignof(S))) S(std::forward<Args>(args)...);
    stats_.push_back({std::move(info), s});
    return *s;
  }
  void check_new(const std::string& name) const;
  std::string path_;
  const Tick* when_;
  std::vector<Entry> stats_;
  StatArena arena_;
  PowerDecl power_;
};

// Every live group, by path. One per process, like the SystemC hierarchy.
class StatRegistry {
 public:
  static StatRegistry& instance();
  void add(StatGroup* g);
  void remove(StatGroup* g);
  const StatGroup* find(const std::string& path) const;
  const std::map<std::string, StatGroup*>& groups() const { return groups_; }
  nlohmann::json to_json() const;
  // Every live group's power declaration, by path (kept past the groups'
  // end, as windowed() keeps the counters).
  std::map<std::string, PowerDecl> power_declarations() const;

  // Bucketing per window of simulated time, for counters created from now on.
  void enable_windows(WindowSpec spec) { windows_ = std::move(spec); }
  void disable_windows() { windows_ = {}; }
  const WindowSpec& windows() const { return windows_; }
  // Counters made now may have windows (Counter::add).
  bool windows_on() const { return windows_.length != 0; }
  // The bucketed counters of every live group.
  WindowedStats windowed() const;

 private:
  std::map<std::string, StatGroup*> groups_;
  WindowSpec windows_;
};

}  // namespace edflow::sim
