#include "apps/series_power.h"

#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include "common/output_file.h"

namespace edflow::app {

namespace {

using nlohmann::json;

// Every module any window priced, in the order of the first window's rows.
std::vector<std::string> modules_of(const power::PowerTimeSeries& s) {
  std::vector<std::string> out;
  for (const auto& w : s.windows())
    for (const auto& m : w.modules)
      if (std::find(out.begin(), out.end(), m.module) == out.end()) out.push_back(m.module);
  return out;
}

// One window's rows: (block, series, W).
std::vector<std::tuple<std::string, std::string, double>> rows_of(const power::PowerEstimate& w,
                                                                  const std::vector<std::string>& modules) {
  std::vector<std::tuple<std::string, std::string, double>> rows = {
      {"power", "total_dynamic_w", w.total_dynamic_w}, {"power", "edflow_dynamic_w", w.edflow_dynamic_w},
      {"power", "activity_w", w.activity_w},           {"power", "static_w", w.device_static_w},
      {"power", "fixed_w", w.fixed_w}};
  for (const auto& m : modules) {
    const auto& p = w.at(m);
    rows.emplace_back("power." + m, "activity_w", p.action_w);
    rows.emplace_back("power." + m, "clock_w", p.idle_w);
    rows.emplace_back("power." + m, "static_w", p.static_w);
  }
  return rows;
}

}  // namespace

sim::Tick common_window(sim::Tick a, sim::Tick b) { return a && b ? std::gcd(a, b) : a ? a : b; }

sim::WindowedStats coarser_windows(const sim::WindowedStats& w, sim::Tick length) {
  if (length == w.length) return w;
  if (w.length == 0 || length % w.length != 0)
    throw std::logic_error("coarser_windows: not a multiple of the bucket length");
  const uint64_t k = length / w.length;
  sim::WindowedStats out{length, w.max_windows, w.overflow, {}};
  for (const auto& g : w.groups) {
    auto& og = out.groups.emplace_back(sim::WindowedStats::Group{g.path, {}, g.power});
    for (const auto& c : g.counters) {
      auto& oc = og.counters.emplace_back(sim::WindowedStats::Counter{c.name, {}});
      for (const auto& [win, n] : c.buckets) {  // ascending: merged runs stay ascending
        if (!oc.buckets.empty() && oc.buckets.back().first == win / k) oc.buckets.back().second += n;
        else oc.buckets.emplace_back(win / k, n);
      }
    }
  }
  return out;
}

json series_power_json(const power::PowerTimeSeries& s, double window_us, const power::Calibration& cal,
                       const std::string& profile) {
  const auto modules = modules_of(s);
  json j = {{"window_us", window_us}, {"windows", s.windows().size()}, {"profile", profile}};
  // Named as fitted: they scale every watt below (power/profiles/*.toml [calibration]).
  j["fitted_calibration"] = {{"activity", cal.activity}, {"idle", cal.idle}, {"fixed", cal.fixed},
                             {"note", "fitted by `edflow-vp resources --calibrate` to the thesis's Fig. 6.20 "
                                      "(1 = not fitted); they scale the activity, clock and fixed watts"}};
  std::map<std::string, std::vector<double>> series;
  for (const auto& w : s.windows())
    for (const auto& [block, name, v] : rows_of(w, modules)) series[block + "/" + name].push_back(v);
  for (const auto& [key, v] : series) {
    const auto slash = key.find('/');
    const std::string block = key.substr(0, slash), name = key.substr(slash + 1);
    if (block == "power") j[name] = v;
    else j["modules"][block.substr(6)][name] = v;
  }
  return j;
}

void add_power_to_series_csv(const std::string& path, const power::PowerTimeSeries& s, double window_us) {
  std::ifstream in(path);
  std::string header, line, out;
  if (!std::getline(in, header)) throw std::runtime_error("--series: cannot read back " + path);
  out = header + "\n";
  const auto modules = modules_of(s);
  size_t next = 0;  // the first window whose power is not written yet
  const auto power_until = [&](size_t end) {
    for (; next < std::min(end, s.windows().size()); ++next)
      for (const auto& [block, name, v] : rows_of(s.windows()[next], modules))
        if (v != 0)
          out += fmt::format("{},{},{},{},{:.9g}\n", next * window_us, (next + 1) * window_us, block, name, v);
  };
  while (std::getline(in, line)) {
    const auto w = static_cast<size_t>(std::llround(std::stod(line.substr(0, line.find(','))) / window_us));
    power_until(w);  // the windows before this row's
    out += line + "\n";
  }
  power_until(s.windows().size());
  output::write_file(path, out);
}

}  // namespace edflow::app
