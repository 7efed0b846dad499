#include "power/estimator.h"

#include <algorithm>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace edflow::power {

namespace {

std::string ip_of(const std::string& module) { return module.substr(0, module.find('.')); }

double idle_of(const TechProfile& p, const Resources& r, double mhz) {
  const auto& k = p.idle_uw_per_mhz;
  return 1e-6 * mhz * p.calibration.idle *
         (k.lut * r.lut + k.ff * r.ff + k.bram18k * static_cast<double>(r.bram18k) +
          k.dsp * static_cast<double>(r.dsp));
}

double static_of(const TechProfile& p, const Resources& r) {
  const auto& k = p.static_uw;
  return 1e-6 * (k.lut * r.lut + k.ff * r.ff + k.bram18k * static_cast<double>(r.bram18k) +
                 k.dsp * static_cast<double>(r.dsp));
}

ModulePower& row(std::vector<ModulePower>& rows, const std::string& module) {
  for (auto& m : rows)
    if (m.module == module) return m;
  rows.push_back({module});
  return rows.back();
}

}  // namespace

PowerEstimate estimate_power(const TechProfile& p, const ResourceTable& res, const Activity& a,
                             double clock_mhz) {
  PowerEstimate e;
  e.profile = p.name;
  e.seconds = a.seconds;
  e.clock_mhz = clock_mhz;
  e.events_in = a.events_in;
  e.flow_vectors = a.flow_vectors;
  for (auto& r : res.rows) {  // IP rows first keep the table order
    auto& m = row(e.modules, r.module);
    m.idle_w = idle_of(p, r.r, clock_mhz);
    m.static_w = static_of(p, r.r);
  }
  const double t = a.seconds > 0 ? a.seconds : 1.0;
  for (auto& [module, counts] : a.modules) {
    const bool child = module.find('.') != std::string::npos;
    if (child) row(e.modules, ip_of(module));  // the IP row first: no reallocation below
    auto& pe = row(e.modules, module);
    ModulePower* ip = child ? &row(e.modules, ip_of(module)) : nullptr;
    for (size_t i = 0; i < kActions; ++i) {
      const double w = counts[i] * p.energy_pj[i] * 1e-12 * p.calibration.activity / t;
      pe.per_action_w[i] += w;
      pe.action_w += w;
      if (ip) {
        ip->per_action_w[i] += w;
        ip->action_w += w;
      }
    }
  }
  for (auto& m : e.modules) {
    if (m.module.find('.') != std::string::npos) continue;  // children are inside their IP
    e.idle_w += m.idle_w;
    e.activity_w += m.action_w;
    if (m.module == "sfast" || m.module == "abmof") e.edflow_dynamic_w += m.dynamic_w();
  }
  e.ps7_w = p.calibration.fixed * p.ps7_w;
  e.clocking_w = p.calibration.fixed * p.clocking_w;
  e.other_pl_w = p.calibration.fixed * p.other_pl_w;
  e.fixed_w = e.ps7_w + e.clocking_w + e.other_pl_w;
  e.total_dynamic_w = e.idle_w + e.activity_w + e.fixed_w;
  e.device_static_w = p.device_static_w;
  for (auto& m : e.modules)
    if (m.module.find('.') == std::string::npos) e.device_static_w += m.static_w;
  if (a.events_in) {
    e.energy_per_event_j = e.edflow_dynamic_w * t / static_cast<double>(a.events_in);
    e.activity_energy_per_event_j =
        (e.at("sfast").action_w + e.at("abmof").action_w) * t / static_cast<double>(a.events_in);
  }
  if (a.flow_vectors)
    e.energy_per_flow_vector_j = e.edflow_dynamic_w * t / static_cast<double>(a.flow_vectors);
  return e;
}

const ModulePower& PowerEstimate::at(const std::string& module) const {
  for (auto& m : modules)
    if (m.module == module) return m;
  static const ModulePower none;
  return none;
}

nlohmann::json PowerEstimate::to_json() const {
  nlohmann::json j;
  j["profile"] = profile;
  j["seconds"] = seconds;
  j["clock_mhz"] = clock_mhz;
  j["total_dynamic_w"] = total_dynamic_w;
  j["edflow_dynamic_w"] = edflow_dynamic_w;
  j["activity_w"] = activity_w;
  j["idle_w"] = idle_w;
  j["fixed_w"] = fixed_w;
  j["fixed"] = {{"ps7_w", ps7_w}, {"clocking_w", clocking_w}, {"other_pl_w", other_pl_w}};
  j["static_w"] = device_static_w;
  j["energy_per_event_nj"] = energy_per_event_j * 1e9;
  j["energy_per_flow_vector_nj"] = energy_per_flow_vector_j * 1e9;
  j["activity_energy_per_event_nj"] = activity_energy_per_event_j * 1e9;
  for (auto& m : modules) {
    auto& o = j["modules"][m.module];
    o = {{"dynamic_w", m.dynamic_w()}, {"idle_w", m.idle_w}, {"activity_w", m.action_w},
         {"static_w", m.static_w}};
    for (size_t i = 0; i < kActions; ++i)
      if (m.per_action_w[i] != 0) o["actions_w"][action_name(static_cast<Action>(i))] = m.per_action_w[i];
  }
  return j;
}

void PowerTimeSeries::add_window(const Activity& window) {
  starts_.push_back(end_);
  windows_.push_back(estimate_power(profile_, resources_, window, clock_mhz_));
  end_ += window.seconds;
}

void PowerTimeSeries::add_snapshot(const Activity& cumulative) {
  add_window(cumulative.minus(last_));
  last_ = cumulative;
}

// Columns: the window (t_start_s, t_end_s), its events and flow vectors, the
// totals (W: total on-chip dynamic, EDFLOW IP dynamic, activity part,
// device static; J: the window's energy, dynamic + static), the fixed blocks
// the model has no activity for (PS7, clocking, other PL: W), then per
// module (the resource table's rows, then any other module with activity)
// <module>.static_w, <module>.clock_w (clock tree and idle control) and
// <module>.activity_w (the actions counted in the window).
std::string PowerTimeSeries::csv() const {
  std::vector<std::string> modules;
  for (auto& r : resources_.rows) modules.push_back(r.module);
  std::vector<std::string> extra;
  for (auto& w : windows_)
    for (auto& m : w.modules)
      if (std::find(modules.begin(), modules.end(), m.module) == modules.end() &&
          std::find(extra.begin(), extra.end(), m.module) == extra.end())
        extra.push_back(m.module);
  std::sort(extra.begin(), extra.end());
  modules.insert(modules.end(), extra.begin(), extra.end());

  std::string out =
      "t_start_s,t_end_s,events_in,flow_vectors,total_dynamic_w,edflow_dynamic_w,activity_w,static_w,"
      "energy_j,ps7_w,clocking_w,other_pl_w";
  for (auto& m : modules) out += fmt::format(",{0}.static_w,{0}.clock_w,{0}.activity_w", m);
  out += "\n";
  for (size_t i = 0; i < windows_.size(); ++i) {
    const auto& w = windows_[i];
    out += fmt::format("{:.9g},{:.9g},{},{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}",
                       starts_[i], starts_[i] + w.seconds, w.events_in, w.flow_vectors,
                       w.total_dynamic_w, w.edflow_dynamic_w, w.activity_w, w.device_static_w,
                       (w.total_dynamic_w + w.device_static_w) * w.seconds, w.ps7_w, w.clocking_w,
                       w.other_pl_w);
    for (auto& m : modules) {
      const auto& p = w.at(m);
      out += fmt::format(",{:.9g},{:.9g},{:.9g}", p.static_w, p.idle_w, p.action_w);
    }
    out += "\n";
  }
  return out;
}

}  // namespace edflow::power
