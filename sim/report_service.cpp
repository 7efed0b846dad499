#include "sim/report_service.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "sim/kind_histogram.h"
#include "sim/stats.h"

namespace edflow::sim {

using nlohmann::json;

json service_json(const Pe& pe, Tick span) {
  const double period = static_cast<double>(pe.clock_domain().period());
  json j;
  if (const auto* h = dynamic_cast<const KindHistogram*>(pe.stats().find("service_cycles"))) {
    j = KindHistogram::summary(h->histogram(KindHistogram::kAll));
    j["source"] = "cost_formula";
    pe.stats().to_json(*h, j["by_kind"]);
    j["by_kind"] = j["by_kind"]["by_kind"];  // the kinds alone (unit and description are in stats)
  } else {  // its II is its cost: nothing else adds to its busy time
    const auto items = pe.items_in();
    const double work = static_cast<double>(pe.busy_time()) / period;
    j = {{"count", items}, {"mean", items ? work / static_cast<double>(items) : 0.0}, {"work", work},
         {"source", "ii"}};
  }
  j["utilisation"] = span ? j["work"].get<double>() * period / static_cast<double>(span) : 0.0;
  return j;
}

// The bounding PE of a set: its name, utilisation and what it needs per item.
static json bound_json(const json& pes, const std::string& name) {
  const auto& s = pes[name]["service_cycles"];
  json b = {{"pe", name},
            {"utilisation", s["utilisation"]},
            {"service_mean_cycles", s["mean"]},
            {"work_cycles", s["work"]}};
  // The kind that costs it most per item: what it needs for the items that matter.
  if (s.contains("by_kind")) {
    std::string kind;
    double most = -1;
    for (auto& [k, d] : s["by_kind"].items())
      if (d["mean"].get<double>() > most) most = d["mean"].get<double>(), kind = k;
    if (!kind.empty())  // a PE that had no item has no kind
      b["costliest_kind"] = {{"kind", kind}, {"mean_cycles", most}, {"count", s["by_kind"][kind]["count"]}};
  }
  return b;
}

void add_service_sections(json& r, Tick span) {
  // The most work overall, and within each module of the hierarchy (the
  // EDFLOW IP's own bound beside the camera's AER and USB links, SFAST's,
  // ABMOF's, each scale's): a PE counts for every module above it.
  std::map<std::string, std::pair<double, std::string>> by_module;
  std::pair<double, std::string> top{-1.0, ""};
  for (auto* pe : Pe::all()) {
    auto& p = r["pes"][pe->name()];
    p["service_cycles"] = service_json(*pe, span);
    if (const auto* d = dynamic_cast<const Distribution*>(pe->stats().find("latency_stream_end")))
      if (d->count()) pe->stats().to_json(*d, p["latency_stream_end_cycles"]);
    const std::pair<double, std::string> u{p["service_cycles"]["utilisation"].get<double>(), pe->name()};
    for (const auto* up = pe->get_parent_object(); up; up = up->get_parent_object()) {
      auto& m = by_module[up->name()];
      if (m.second.empty() || u.first > m.first) m = u;
    }
    if (u.first > top.first) top = u;
  }
  if (top.second.empty()) return;
  json b = bound_json(r["pes"], top.second);
  b["by_module"] = json::object();
  for (auto& [module, u] : by_module) b["by_module"][module] = bound_json(r["pes"], u.second);
  r["bottleneck"] = b;
}

static std::string bound_line(const std::string& scope, const json& b) {
  std::string kind;
  if (b.contains("costliest_kind"))
    kind = fmt::format(", {:.1f} per {} item ({} of them)", b["costliest_kind"]["mean_cycles"].get<double>(),
                       b["costliest_kind"]["kind"].get<std::string>(),
                       b["costliest_kind"]["count"].get<uint64_t>());
  return fmt::format("  bounding PE{} (most work): {}: service II {:.1f} cycles per item{}; utilisation {:.1f}%\n",
                     scope, b["pe"].get<std::string>(), b["service_mean_cycles"].get<double>(), kind,
                     100 * b["utilisation"].get<double>());
}

std::string bottleneck_line(const json& r) {
  if (!r.contains("bottleneck")) return {};
  const auto& b = r["bottleneck"];
  std::string s = bound_line("", b);
  // On the terminal the blocks of the camera (top.edflow, top.davis_controller),
  // where their bound is not the overall one; the JSON has every level.
  for (auto& [module, m] : b["by_module"].items())
    if (m["pe"] != b["pe"] && std::count(module.begin(), module.end(), '.') == 1 &&
        m["work_cycles"].get<double>() > 0)
      s += bound_line(" of " + module, m);
  return s;
}

}  // namespace edflow::sim
