#include "sim/trace_series.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "common/output_file.h"
#include "sim/pe.h"

namespace edflow::sim {

using nlohmann::json;

SeriesTrace::SeriesTrace(std::string csv_path, Tick window) : csv_(std::move(csv_path)), window_(window) {
  if (window_ == 0) throw std::invalid_argument("--series-window-us must be above 0");
}

uint64_t SeriesTrace::window_of(Tick t) {
  const uint64_t w = t / window_;
  if (w >= kMaxWindows) {
    truncated_ = true;
    return kMaxWindows;
  }
  windows_ = std::max(windows_, w + 1);
  return w;
}

template <class V>
static auto& at(std::vector<V>& v, uint64_t w) {
  if (v.size() <= w) v.resize(w + 1);
  return v[w];
}

void SeriesTrace::item(const Pe& pe, Tick start, Tick, Tick, const char*, uint64_t) {
  const uint64_t w = window_of(start);
  if (!done_ && w < kMaxWindows) ++at(items_[pe.name()], w);
}

void SeriesTrace::hold(Fifo& f, Tick until) {
  for (Tick t = f.last_t; t < until;) {
    const uint64_t w = window_of(t);
    if (w >= kMaxWindows) break;
    const Tick end = std::min(until, (w + 1) * window_);
    at(f.level_time, w) += static_cast<long double>(f.level) * static_cast<long double>(end - t);
    auto& m = at(f.max, w);
    m = std::max(m, f.level);
    t = end;
  }
  f.last_t = std::max(f.last_t, until);
}

void SeriesTrace::level(const FifoBase& fifo, Tick t, size_t level) {
  if (done_) return;
  Fifo& f = fifos_[fifo.path()];
  hold(f, t);
  f.level = level;
  const uint64_t w = window_of(t);
  if (w < kMaxWindows) at(f.max, w) = std::max(at(f.max, w), level);
}

void SeriesTrace::instant(std::string_view place, const char* what, Tick t, uint64_t) {
  const uint64_t w = window_of(t);
  if (!done_ && w < kMaxWindows) ++at(instants_[std::string(place) + " " + what], w);
}

void SeriesTrace::finish(Tick end) {
  if (done_) return;
  if (end != kNever) {
    if (end > 0) window_of(end - 1);
    for (auto& [path, f] : fifos_) hold(f, end);
  }
  done_ = true;
  // Written atomically (a temporary renamed when complete, every write
  // checked); numbers in their shortest exact form, so 1234567 us stays
  // 1234567 rather than 6 significant digits.
  output::OutputFile file(csv_);
  std::ostream& o = file.ostream();
  o << "t_start_us,t_end_us,block,series,value\n";
  const double wus = static_cast<double>(window_) / static_cast<double>(kPsPerUs);
  const auto row = [&](uint64_t w, const std::string& block, const char* series, double v) {
    if (v != 0) o << fmt::format("{},{},{},{},{}\n", w * wus, (w + 1) * wus, block, series, v);
  };
  for (uint64_t w = 0; w < windows_; ++w) {
    for (auto& [name, v] : items_)
      if (w < v.size()) row(w, name, "items", static_cast<double>(v[w])), row(w, name, "items_per_s", v[w] / (wus * 1e-6));
    for (auto& [path, f] : fifos_) {
      if (w < f.max.size()) row(w, path, "occupancy_max", static_cast<double>(f.max[w]));
      if (w < f.level_time.size()) row(w, path, "occupancy_mean", static_cast<double>(f.level_time[w] / window_));
    }
    for (auto& [key, v] : instants_) {
      const auto sp = key.find(' ');
      if (w < v.size()) row(w, key.substr(0, sp), key.substr(sp + 1).c_str(), static_cast<double>(v[w]));
    }
  }
  file.commit();
}

json SeriesTrace::to_json() const {
  const auto padded = [&](auto v) {
    v.resize(windows_);
    return json(v);
  };
  json j = {{"window_us", static_cast<double>(window_) / static_cast<double>(kPsPerUs)},
            {"windows", windows_},
            {"csv", csv_},
            {"truncated", truncated_},
            {"fifos", json::object()},
            {"pes", json::object()},
            {"instants", json::object()}};
  for (auto& [path, f] : fifos_) {
    std::vector<double> mean;
    for (auto lt : f.level_time) mean.push_back(static_cast<double>(lt / window_));
    j["fifos"][path] = {{"occupancy_max", padded(f.max)}, {"occupancy_mean", padded(mean)}};
  }
  for (auto& [name, v] : items_) j["pes"][name] = {{"items", padded(v)}};
  for (auto& [key, v] : instants_) j["instants"][key] = padded(v);
  return j;
}

}  // namespace edflow::sim
