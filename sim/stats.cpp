#include "sim/stats.h"

#include <algorithm>
#include <cstddef>
#include <new>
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

void Counter::to_json(const StatInfo& info, json& out) const {
  out = header(info);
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

double Distribution::percentile(double q) const { return quantile_of(histogram(), count(), q); }

void Distribution::to_json(const StatInfo& info, json& out) const {
  out = header(info);
  const uint64_t samples = count();  // a walk over the counts: once
  out["count"] = samples;
  out["mean"] = mean_of(samples);
  out["min"] = min();
  out["max"] = max();
  const auto h = histogram();  // sorted once for the three percentiles and the bins
  out["p50"] = quantile_of(h, samples, 0.50);
  out["p95"] = quantile_of(h, samples, 0.95);
  out["p99"] = quantile_of(h, samples, 0.99);
  // Keep the report readable: the exact histogram when it is small.
  if (h.size() <= 64) {
    json bins = json::array();
    for (auto& [v, n] : h) bins.push_back({v, n});
    out["histogram"] = bins;
  }
}

size_t LevelHistogram::max_seen() const {
  size_t top = time_at_.size() - 1;
  while (top > 0 && time_at_[top] == 0) --top;
  return std::max(top, max_noted_);
}

Tick LevelHistogram::total_time() const {
  Tick total = 0;
  for (Tick t : time_at_) total += t;
  return total;
}

double LevelHistogram::mean() const {
  const Tick total = total_time();
  if (total == 0) return 0.0;
  long double acc = 0;
  for (size_t l = 0; l < time_at_.size(); ++l) acc += static_cast<long double>(l) * time_at_[l];
  return static_cast<double>(acc / total);
}

void LevelHistogram::to_json(const StatInfo& info, json& out) const {
  out = header(info);
  out["capacity"] = max_level();
  out["max"] = max_seen();
  out["mean"] = mean();
  const double total = static_cast<double>(total_time());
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

StatArena::~StatArena() {
  for (auto& [p, size] : chunks_) ::operator delete(p, size, std::align_val_t{64});
}

void* StatArena::allocate(size_t size, size_t align) {
  size_t at = (used_ + align - 1) / align * align;
  if (chunks_.empty() || at + size > chunks_.back().second) {
    const size_t n = std::max(kChunk, size);
    chunks_.emplace_back(::operator new(n, std::align_val_t{64}), n);  // a line's start
    at = 0;
  }
  used_ = at + size;
  return static_cast<std::byte*>(chunks_.back().first) + at;
}

StatGroup::StatGroup(std::string path, const Tick* when) : path_(std::move(path)), when_(when) {
  StatRegistry::instance().add(this);
}

StatGroup::~StatGroup() {
  StatRegistry::instance().remove(this);
  for (auto it = stats_.rbegin(); it != stats_.rend(); ++it) it->stat->~Stat();
}

void StatGroup::check_new(const std::string& name) const {
  if (find(name))
    throw std::logic_error("statistic " + path_ + "." + name + " registered twice");
}

Counter& StatGroup::counter(std::string name, std::string unit, std::string desc) {
  return counter(std::move(name), std::move(unit), std::move(desc), when_);
}

Counter& StatGroup::counter(std::string name, std::string unit, std::string desc, const Tick* when) {
  const auto& spec = StatRegistry::instance().windows();
  std::unique_ptr<WindowedCount> windows;
  if (when && spec.length && spec.names.count(name))
    windows = std::make_unique<WindowedCount>(spec.length, spec.max_windows);
  return add<Counter>({std::move(name), std::move(unit), std::move(desc)}, when,
                      std::move(windows));
}

Distribution& StatGroup::distribution(std::string name, std::string unit, std::string desc,
                                      double scale) {
  return add<Distribution>({std::move(name), std::move(unit), std::move(desc)}, scale);
}

LevelHistogram& StatGroup::level_histogram(std::string name, std::string desc, size_t max_level,
                                           double tick_scale) {
  return add<LevelHistogram>({std::move(name), "items", std::move(desc)}, max_level, tick_scale);
}

const Stat* StatGroup::find(const std::string& name) const {
  for (auto& e : stats_)
    if (e.info.name == name) return e.stat;
  return nullptr;
}

void StatGroup::declare_power(PowerDecl d) {
  if (power_.declared()) throw std::logic_error(path_ + ": its power is declared twice");
  if (!d.declared()) throw std::logic_error(path_ + ": a power declaration needs a module or why it is not priced");
  power_ = std::move(d);
}

void StatGroup::to_json(json& out) const {
  out = json::object();
  for (auto& e : stats_) e.stat->to_json(e.info, out[e.info.name]);
}

void StatGroup::to_json(const Stat& s, json& out) const {
  for (auto& e : stats_)
    if (e.stat == &s) return s.to_json(e.info, out);
  throw std::logic_error("a statistic not in " + path_ + " reported as one of its");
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
    WindowedStats::Group wg{path, {}, g->power()};
    for (auto& e : g->stats()) {
      const auto* c = dynamic_cast<const Counter*>(e.stat);
      if (!c || !c->windows()) continue;
      wg.counters.push_back({e.info.name, c->windows()->buckets()});
      out.overflow = out.overflow || c->windows()->overflow();
    }
    if (!wg.counters.empty()) out.groups.push_back(std::move(wg));
  }
  return out;
}

std::map<std::string, PowerDecl> StatRegistry::power_declarations() const {
  std::map<std::string, PowerDecl> out;
  for (auto& [path, g] : groups_)
    if (g->power().declared()) out.emplace(path, g->power());
  return out;
}

json StatRegistry::to_json() const {
  json out = json::object();
  for (auto& [path, g] : groups_) g->to_json(out[path]);
  return out;
}

}  // namespace edflow::sim
