#include "apps/fifo_search.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "platforms/davis346zynq/ps/ps_config.h"

namespace edflow::app {

using nlohmann::json;

namespace {

std::string group_of(const std::string& name) {
  const auto dot = name.rfind('.');
  return dot == std::string::npos ? "" : name.substr(0, dot);
}
std::string leaf_of(const std::string& name) { return name.substr(name.rfind('.') + 1); }
bool has(const std::string& s, const char* part) { return s.find(part) != std::string::npos; }
bool is_level(const std::string& leaf) {
  return has(leaf, "throttle") || has(leaf, "almost_full") || has(leaf, "width") || has(leaf, "drop");
}
bool is_int(const json& p) { return p.contains("default") && p["default"].is_number_integer(); }

}  // namespace

std::vector<std::string> FifoParam::sets(int depth) const {
  std::vector<std::string> s = {fmt::format("{}={}", name, depth)};
  if (!level.empty()) {
    // The throttle keeps its share of the FIFO (as built 1001 of 1024) and
    // stays below the depth, as the platform requires.
    const double share = static_cast<double>(level_as_built) / as_built;
    const int l = std::clamp(static_cast<int>(std::lround(share * depth)), 1, std::max(1, depth - 1));
    s.push_back(fmt::format("{}={}", level, l));
  }
  return s;
}

std::vector<FifoParam> fifo_params(const json& params) {
  std::vector<FifoParam> out;
  for (const auto& [name, p] : params.items()) {
    const std::string leaf = leaf_of(name), group = group_of(name);
    const bool fifo = has(leaf, "fifo") || (group.size() >= 5 && group.substr(group.size() - 5) == ".fifo");
    if (!fifo || is_level(leaf) || !is_int(p)) continue;
    FifoParam f{name, p["default"].get<int>(), p["range"][0].get<int>(), "", 0};
    out.push_back(f);
  }
  // A throttle level belongs to the depth of its group, or in a group of
  // several depths to the one whose leaf starts the same ("ip_").
  for (const auto& [name, p] : params.items()) {
    const std::string leaf = leaf_of(name), group = group_of(name);
    if (!has(leaf, "throttle") || !is_int(p)) continue;
    std::vector<FifoParam*> same;
    for (auto& f : out)
      if (group_of(f.name) == group) same.push_back(&f);
    const std::string head = leaf.substr(0, leaf.find('_'));
    for (auto* f : same)
      if (same.size() == 1 || leaf_of(f->name).substr(0, leaf_of(f->name).find('_')) == head) {
        f->level = name;
        f->level_as_built = p["default"].get<int>();
        f->min = std::max(f->min, 2);  // a level below the depth needs depth >= 2
      }
  }
  return out;
}

Figures figures_of(const json& r, int exit_code, const std::string& error) {
  Figures f;
  if (r.is_discarded() || !r.is_object() || !r.contains("run")) {
    f.error = error.empty() ? "no report" : error;
    return f;
  }
  const std::string status = r["run"].value("status", "");
  f.ran = exit_code == 0 && status == "completed";
  if (!f.ran) f.error = !error.empty() ? error : "run " + status;
  for (const auto& d : r["drops"])
    f.losses[d.value("place", "") + ": " + d.value("reason", "")] += d.value("count", uint64_t{0});
  const double sim_s = r["run"].value("simulated_time_s", 0.0);
  const auto& host = r["output"]["host"];
  f.throughput = sim_s > 0 ? host.value("events", 0.0) / sim_s : 0;
  f.p99_us = host["latency_us"]["p99"].is_number() ? host["latency_us"]["p99"].get<double>() : 0;
  for (const auto& [name, q] : r["fifos"].items())
    f.fifos[name] = {q.value("depth", 0), q["occupancy"].value("max", 0.0)};
  return f;
}

std::string not_exercised(const FifoParam& p, const std::vector<json>& reports) {
  // The PS (its parameters are PsConfig's) is built only when the run has
  // firmware to run; its report's output.ps says that it ran.
  bool of_ps = false;
  davis::PsConfig{}.visit([&](const auto& param) { of_ps |= p.name == param.name(); });
  for (const auto& r : reports)
    if (!of_ps || (r.contains("output") && r["output"].contains("ps"))) return "";
  return fmt::format("not exercised: {} is a FIFO of the PS, which runs only with firmware (fifo-size "
                     "--script or --usb-control); the as-built run has no PS, so no depth "
                     "of it can lose anything",
                     p.name);
}

std::string verdict(const Figures& probe, const Figures& base, const Tolerance& tol) {
  if (!probe.ran) return "run failed: " + probe.error;
  for (const auto& [where, n] : probe.losses) {
    const auto it = base.losses.find(where);
    const uint64_t before = it == base.losses.end() ? 0 : it->second;
    if (n > before) return fmt::format("+{} lost at {}", n - before, where);
  }
  if (probe.throughput < base.throughput * (1 - tol.throughput_pct / 100))
    return fmt::format("throughput {:+.3g} %", 100 * (probe.throughput / base.throughput - 1));
  if (probe.p99_us > base.p99_us * (1 + tol.latency_pct / 100))
    return fmt::format("p99 latency {:.4g} us against {:.4g}", probe.p99_us, base.p99_us);
  return "";
}

int Search::lo() const {
  int lo = param.min - 1;
  for (const auto& [d, v] : probed)
    if (!v.empty()) lo = std::max(lo, d);
  return lo;
}

int Search::hi() const {
  const int l = lo();
  for (const auto& [d, v] : probed)
    if (v.empty() && d > l) return d;
  return param.as_built;
}

std::vector<int> Search::next(size_t k) const {
  const int l = lo(), h = hi();
  std::vector<int> out;
  for (size_t i = 1; i <= k; ++i) {
    // Bisection (k points split the gap in k + 1); after a non-monotone
    // point, a linear scan up from the highest failing depth.
    const int d = non_monotone ? l + static_cast<int>(i)
                               : l + static_cast<int>(std::lround(double(h - l) * i / (k + 1)));
    if (d > l && d < h && (out.empty() || out.back() != d) && !probed.count(d)) out.push_back(d);
  }
  return out;
}

void Search::record(int depth, const std::string& v) {
  probed[depth] = v;
  const int l = lo();
  for (const auto& [d, w] : probed)
    if (w.empty() && d < l && !non_monotone) {
      non_monotone = true;
      non_monotone_note = fmt::format("depth {} passes but {} fails ({}): linear scan above {}", d, l, probed[l], l);
    }
}

}  // namespace edflow::app
