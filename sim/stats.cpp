#include "sim/stats.h"

#include <algorithm>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace edflow::sim {

using nlohmann::json;

static json header(const StatInfo& i) { return json{{"unit", i.unit}, {"desc", i.desc}}; }

void WindowedCount::add_slow(uint64_t w, uint64_t n) {
  auto it = std::lower_bound(buckets_.begin(), buckets_.end(), w,
                             [](const auto& b, uint64_t x) { return b.first < x; });
  if (it != buckets_.end() && it->first == w) it->second += n;
  else buckets_.insert(it, {w, n});
}

Counter::Counter(StatInfo info, const Tick* when) : Stat(std::move(info)), when_(when) {
  const auto& spec = StatRegistry::instance().windows();
  if (when_ && spec.length && spec.names.count(this->info().name))
    windows_ = std::make_unique<WindowedCount>(spec.length, spec.max_windows);
}

void Counter::to_json(json& out) const {
  out = header(info());
  out["value"] = value_;
}

std::vector<std::pair<double, uint64_t>> Distribution::histogram() const {
  std::vector<std::pair<uint64_t, uint64_t>> raw;
  raw.reserve(values_.size());
  values_.for_each([&](uint64_t v, uint64_t n) { raw.emplace_back(v, n); });
  std::sort(raw.begin(), raw.end());
  std::vector<std::pair<double, uint64_t>> out;
  out.reserve(raw.size());
  for (auto& [v, n] : raw) out.emplace_back(v / scale_, n);
  return out;
}

// The q-quantile of a sorted histogram of count samples.
static double quantile_of(const std::vector<std::pair<double, uint64_t>>& h, uint64_t count,
                          double q) {
  if (count == 0) return 0.0;
  const double target = q * static_cast<double>(count);
  uint64_t seen = 0;
  for (auto& [v, n] : h) {
    seen += n;
    if (static_cast<double>(seen) >= target) return v;
  }
  return h.back().first;
}

double Distribution::percentile(double q) const { return quantile_of(histogram(), count_, q); }

void Distribution::to_json(json& out) const {
  out = header(info());
  out["count"] = count_;
  out["mean"] = mean();
  out["min"] = min();
  out["max"] = max();
  const auto h = histogram();  // sorted once for the three percentiles and the bins
  out["p50"] = quantile_of(h, count_, 0.50);
  out["p95"] = quantile_of(h, count_, 0.95);
  out["p99"] = quantile_of(h, count_, 0.99);
  // Keep the report readable: the exact histogram when it is small.
  if (h.size() <= 64) {
    json bins = json::array();
    for (auto& [v, n] : h) bins.push_back({v, n});
    out["histogram"] = bins;
  }
}

double LevelHistogram::mean() const {
  if (total_ == 0) return 0.0;
  long double acc = 0;
  for (size_t l = 0; l < time_at_.size(); ++l) acc += static_cast<long double>(l) * time_at_[l];
  return static_cast<double>(acc / total_);
}

void LevelHistogram::to_json(json& out) const {
  out = header(info());
  out["capacity"] = max_level();
  out["max"] = max_seen_;
  out["mean"] = mean();
  const double total = static_cast<double>(total_);
  out["time_full_share"] = total > 0 ? time_at_.back() / total : 0.0;
  out["time_empty_share"] = total > 0 ? time_at_.front() / total : 0.0;
  out["time_full_us"] = time_at_.back() / tick_scale_;
  // Time share per level, as a sparse list of [level, share] for the levels
  // the FIFO visited.
  json levels = json::array();
  for (size_t l = 0; l < time_at_.size(); ++l)
    if (time_at_[l]) levels.push_back({l, time_at_[l] / total});
  if (levels.size() <= 128) out["time_share_by_level"] = levels;
}

StatGroup::StatGroup(std::string path, const Tick* when) : path_(std::move(path)), when_(when) {
  StatRegistry::instance().add(this);
}
StatGroup::~StatGroup() { StatRegistry::instance().remove(this); }

Stat& StatGroup::add(std::unique_ptr<Stat> s) {
  if (find(s->info().name))
    throw std::logic_error("statistic " + path_ + "." + s->info().name + " registered twice");
  stats_.push_back(std::move(s));
  return *stats_.back();
}

Counter& StatGroup::counter(std::string name, std::string unit, std::string desc) {
  return counter(std::move(name), std::move(unit), std::move(desc), when_);
}

Counter& StatGroup::counter(std::string name, std::string unit, std::string desc, const Tick* when) {
  return static_cast<Counter&>(add(std::make_unique<Counter>(
      StatInfo{std::move(name), std::move(unit), std::move(desc)}, when)));
}

Distribution& StatGroup::distribution(std::string name, std::string unit, std::string desc,
                                      double scale) {
  return static_cast<Distribution&>(add(std::make_unique<Distribution>(
      StatInfo{std::move(name), std::move(unit), std::move(desc)}, scale)));
}

LevelHistogram& StatGroup::level_histogram(std::string name, std::string desc, size_t max_level,
                                           double tick_scale) {
  return static_cast<LevelHistogram&>(add(std::make_unique<LevelHistogram>(
      StatInfo{std::move(name), "items", std::move(desc)}, max_level, tick_scale)));
}

const Stat* StatGroup::find(const std::string& name) const {
  for (auto& s : stats_)
    if (s->info().name == name) return s.get();
  return nullptr;
}

void StatGroup::to_json(json& out) const {
  out = json::object();
  for (auto& s : stats_) s->to_json(out[s->info().name]);
}

StatRegistry& StatRegistry::instance() {
  static StatRegistry r;
  return r;
}

void StatRegistry::add(StatGroup* g) {
  if (!groups_.emplace(g->path(), g).second)
    throw std::logic_error("two statistics groups named " + g->path());
}

void StatRegistry::remove(StatGroup* g) {
  auto it = groups_.find(g->path());
  if (it != groups_.end() && it->second == g) groups_.erase(it);
}

const StatGroup* StatRegistry::find(const std::string& path) const {
  auto it = groups_.find(path);
  return it == groups_.end() ? nullptr : it->second;
}

WindowedStats StatRegistry::windowed() const {
  WindowedStats out;
  out.length = windows_.length;
  out.max_windows = windows_.max_windows;
  for (auto& [path, g] : groups_) {
    WindowedStats::Group wg{path, {}};
    for (auto& s : g->stats()) {
      const auto* c = dynamic_cast<const Counter*>(s.get());
      if (!c || !c->windows()) continue;
      wg.counters.push_back({c->info().name, c->windows()->buckets()});
      out.overflow = out.overflow || c->windows()->overflow();
    }
    if (!wg.counters.empty()) out.groups.push_back(std::move(wg));
  }
  return out;
}

json StatRegistry::to_json() const {
  json out = json::object();
  for (auto& [path, g] : groups_) g->to_json(out[path]);
  return out;
}

}  // namespace edflow::sim
