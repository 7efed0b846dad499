// Statistics: named objects with a unit and a description, grouped by the
// hierarchical name of the block they belong to (STYLE.md 8), and one
// dumper for all of them.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <string>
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

class Stat {
 public:
  explicit Stat(StatInfo info) : info_(std::move(info)) {}
  virtual ~Stat() = default;
  const StatInfo& info() const { return info_; }
  virtual void to_json(nlohmann::json& out) const = 0;

 private:
  StatInfo info_;
};

// A count of actions. `when`, if given, points at the simulated time of the
// action being counted (its owner keeps it current); with windows enabled
// (stat_windows.h) each increment is also added to that time's window.
class Counter : public Stat {
 public:
  explicit Counter(StatInfo info, const Tick* when = nullptr);
  void operator+=(uint64_t n) {
    value_ += n;
    if (windows_) windows_->add(*when_, n);
  }
  void operator++() { *this += 1; }
  uint64_t value() const { return value_; }
  const WindowedCount* windows() const { return windows_.get(); }
  void to_json(nlohmann::json& out) const override;

 private:
  uint64_t value_ = 0;
  const Tick* when_;
  std::unique_ptr<WindowedCount> windows_;
};

// A distribution of integer samples (ticks, counts) with exact per-value
// counts, so percentiles are exact. Reported values are raw / scale (for
// example ticks / clock period = cycles).
class Distribution : public Stat {
 public:
  Distribution(StatInfo info, double scale) : Stat(std::move(info)), scale_(scale) {}
  void sample(uint64_t v) {
    ++count_;
    sum_ += v;
    if (v < min_) min_ = v;
    if (v > max_) max_ = v;
    values_.add(v);
  }
  uint64_t count() const { return count_; }
  double mean() const { return count_ ? static_cast<double>(sum_) / count_ / scale_ : 0.0; }
  double min() const { return count_ ? min_ / scale_ : 0.0; }
  double max() const { return count_ ? max_ / scale_ : 0.0; }
  double percentile(double q) const;
  // The per-value counts, sorted by value (values in reported units).
  std::vector<std::pair<double, uint64_t>> histogram() const;
  void to_json(nlohmann::json& out) const override;

 private:
  double scale_;
  uint64_t count_ = 0;
  unsigned __int128 sum_ = 0;
  uint64_t min_ = UINT64_MAX;
  uint64_t max_ = 0;
  GridValueCounts values_;
};

// Time spent at each level of an occupancy (a FIFO's fill level): time
// weighted, so the mean is the time average.
class LevelHistogram : public Stat {
 public:
  LevelHistogram(StatInfo info, size_t max_level, double tick_scale)
      : Stat(std::move(info)), time_at_(max_level + 1, 0), tick_scale_(tick_scale) {}
  void add(size_t level, Tick duration) {
    time_at_[level] += duration;
    total_ += duration;
    if (duration && level > max_seen_) max_seen_ = level;
  }
  void note_level(size_t level) { if (level > max_seen_) max_seen_ = level; }
  size_t max_level() const { return time_at_.size() - 1; }
  size_t max_seen() const { return max_seen_; }
  Tick total_time() const { return total_; }
  Tick time_at(size_t level) const { return time_at_[level]; }
  double mean() const;
  void to_json(nlohmann::json& out) const override;

 private:
  std::vector<Tick> time_at_;
  Tick total_ = 0;
  size_t max_seen_ = 0;
  double tick_scale_;
};

// The statistics of one block, under its hierarchical name. `when`: the
// time of the action its counters count, by default (a PE's accepted item).
class StatGroup {
 public:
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
  const std::vector<std::unique_ptr<Stat>>& stats() const { return stats_; }
  const Stat* find(const std::string& name) const;
  void to_json(nlohmann::json& out) const;

 private:
  Stat& add(std::unique_ptr<Stat> s);
  std::string path_;
  const Tick* when_;
  std::vector<std::unique_ptr<Stat>> stats_;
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

  // Bucketing per window of simulated time, for counters created from now on.
  void enable_windows(WindowSpec spec) { windows_ = std::move(spec); }
  void disable_windows() { windows_ = {}; }
  const WindowSpec& windows() const { return windows_; }
  // The bucketed counters of every live group.
  WindowedStats windowed() const;

 private:
  std::map<std::string, StatGroup*> groups_;
  WindowSpec windows_;
};

}  // namespace edflow::sim
