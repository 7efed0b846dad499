// Exact counts of small integer samples (cycles) per kind of item: a PE's
// service II by kind (models/pe/item_service.h). Sampled on every item of
// every EDFLOW stage, so the common case is one increment in a dense array
// (values below kDense); larger values go to a map.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "sim/stats.h"

namespace edflow::sim {

class KindHistogram : public Stat {
 public:
  static constexpr uint64_t kDense = 128;
  explicit KindHistogram(std::vector<std::string> kinds)
      : kinds_(std::move(kinds)), dense_(kinds_.size() * kDense, 0) {}

  void add(size_t kind, uint64_t v) {
    if (v < kDense) [[likely]] ++dense_[kind * kDense + v];
    else add_slow(kind, v);
  }
  // The dense counts (kind * kDense + value), for an owner that keeps the
  // pointer next to its other per-item fields; they never move.
  uint64_t* dense() { return dense_.data(); }
  [[gnu::noinline]] void add_slow(size_t kind, uint64_t v) { ++sparse_[{kind, v}]; }
  const std::vector<std::string>& kinds() const { return kinds_; }
  // (value, count), ascending, of one kind; of all kinds merged with kind = npos.
  std::vector<std::pair<uint64_t, uint64_t>> histogram(size_t kind) const;
  static constexpr size_t kAll = static_cast<size_t>(-1);
  // {count, mean, min, max, p50, p95, p99, work (the sum), histogram} of a histogram.
  static nlohmann::json summary(const std::vector<std::pair<uint64_t, uint64_t>>& h);
  // Its unit and description, then per kind with samples the summary.
  void to_json(const StatInfo& info, nlohmann::json& out) const override;

 private:
  std::vector<std::string> kinds_;
  std::vector<uint64_t> dense_;  // kind * kDense + value
  std::map<std::pair<size_t, uint64_t>, uint64_t> sparse_;
};

}  // namespace edflow::sim
