#include "sim/kind_histogram.h"

#include <nlohmann/json.hpp>

namespace edflow::sim {

using nlohmann::json;

std::vector<std::pair<uint64_t, uint64_t>> KindHistogram::histogram(size_t kind) const {
  std::map<uint64_t, uint64_t> merged;
  for (size_t k = 0; k < kinds_.size(); ++k) {
    if (kind != kAll && k != kind) continue;
    for (uint64_t v = 0; v < kDense; ++v)
      if (const uint64_t n = dense_[k * kDense + v]) merged[v] += n;
  }
  for (auto& [kv, n] : sparse_)
    if (kind == kAll || kv.first == kind) merged[kv.second] += n;
  return {merged.begin(), merged.end()};
}

json KindHistogram::summary(const std::vector<std::pair<uint64_t, uint64_t>>& h) {
  uint64_t n = 0;
  double sum = 0;
  for (auto& [v, c] : h) n += c, sum += static_cast<double>(v) * static_cast<double>(c);
  const auto quantile = [&](double q) -> uint64_t {
    uint64_t seen = 0;
    for (auto& [v, c] : h)
      if (static_cast<double>(seen += c) >= q * static_cast<double>(n)) return v;
    return h.empty() ? 0 : h.back().first;
  };
  json j = {{"count", n},
            {"mean", n ? sum / static_cast<double>(n) : 0.0},
            {"min", h.empty() ? 0 : h.front().first},
            {"max", h.empty() ? 0 : h.back().first},
            {"p50", quantile(0.5)},
            {"p95", quantile(0.95)},
            {"p99", quantile(0.99)},
            {"work", sum}};
  if (h.size() <= 64) {
    json bins = json::array();
    for (auto& [v, c] : h) bins.push_back({v, c});
    j["histogram"] = bins;
  }
  return j;
}

void KindHistogram::to_json(const StatInfo& info, json& out) const {
  out = {{"unit", info.unit}, {"desc", info.desc}, {"by_kind", json::object()}};
  for (size_t k = 0; k < kinds_.size(); ++k) {
    const auto h = histogram(k);
    if (!h.empty()) out["by_kind"][kinds_[k]] = summary(h);
  }
}

}  // namespace edflow::sim
