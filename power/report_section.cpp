#include "power/report_section.h"

#include <stdexcept>

#include <fmt/format.h>

#include "power/estimator.h"
#include "sim/config_binder.h"

namespace edflow::power {

void design_from_config(const nlohmann::json& effective, DesignConfig& cfg) {
  sim::ConfigBinder binder;
  binder.bind(cfg);
  const auto take = [&](const std::string& from, const std::string& to) {
    auto it = effective.find(from);
    if (it == effective.end() || !it->contains("value") || !binder.has(to)) return;
    const auto& v = (*it)["value"];
    binder.set(to, v.is_string() ? v.get<std::string>() : v.dump(), "run configuration");
  };
  for (auto& [name, entry] : effective.items())
    if (name.rfind("match.", 0) == 0) take(name, name);
  take("abmof.sensor_width", "memory.sensor_width");
  take("abmof.sensor_height", "memory.sensor_height");
  take("aer.dvs_fifo_depth", "aer.dvs_fifo_depth");
  take("edflow.fifo.ip_input", "resources.ip_fifo_depth");
}

nlohmann::json power_section(const nlohmann::json& stats, double seconds,
                             const nlohmann::json& effective, const std::string& profile_name) {
  // The estimate covers SFAST + ABMOF (Table 6.5, Fig. 6.20); EFAST's PEs
  // and timestamp surface have no LUT/FF or energy model, so say so rather
  // than price a design that is not there.
  if (auto it = effective.find("edflow.corner_detector");
      it != effective.end() && (*it)["value"] == "efast")
    throw std::invalid_argument(
        "--power: the power model covers SFAST + ABMOF; EFAST (edflow.corner_detector=efast) has "
        "no resource or power model (its BRAM18K are in the report's output.efast.sae)");
  DesignConfig cfg;
  design_from_config(effective, cfg);
  const TechProfile profile = load_profile(profile_path(profile_name));
  double clock_mhz = 100.0;
  if (auto it = effective.find("clock_mhz"); it != effective.end()) clock_mhz = (*it)["value"].get<double>();
  const auto resources = estimate_resources(cfg, profile.calibration);
  const memory::MultiscaleSliceMemory mem(cfg.memory);
  SliceAccessWidth width;
  for (int s = 0; s < cfg.memory.scales && s < 8; ++s)
    width.abmof_scale[static_cast<size_t>(s)] =
        static_cast<double>(mem.abmof_scale(s).primitives_per_access());
  if (const auto* r = mem.sfast_ram()) width.sfast = static_cast<double>(r->primitives_per_access());
  Activity a = activity_from_stats(stats, seconds, width);
  if (auto it = stats.find("top.sensor"); it != stats.end() && it->contains("items_in"))
    a.events_in = (*it)["items_in"]["value"].get<uint64_t>();
  const auto estimate = estimate_power(profile, resources, a, clock_mhz);
  nlohmann::json j;
  j["profile"] = profile.to_json();
  j["resources"] = resources.to_json();
  j["power"] = estimate.to_json();
  j["activity"] = nlohmann::json::object();
  for (auto& [m, counts] : a.modules)
    for (size_t i = 0; i < kActions; ++i)
      if (counts[i] != 0) j["activity"][m][action_name(static_cast<Action>(i))] = counts[i];
  return j;
}

std::string power_summary(const nlohmann::json& s) {
  const auto& p = s["power"];
  std::string out = fmt::format(
      "  power ({}): total on-chip dynamic {:.3f} W, EDFLOW IP {:.3f} W, activity {:.3f} W, "
      "static {:.3f} W; {:.2f} nJ/event ({:.2f} nJ/event activity)\n",
      p["profile"].get<std::string>(), p["total_dynamic_w"].get<double>(),
      p["edflow_dynamic_w"].get<double>(), p["activity_w"].get<double>(),
      p["static_w"].get<double>(), p["energy_per_event_nj"].get<double>(),
      p["activity_energy_per_event_nj"].get<double>());
  out += fmt::format("  {:<30} {:>9} {:>9} {:>8} {:>8} {:>7} {:>5}\n", "module", "dyn W", "act W",
                     "LUT", "FF", "BRAM18K", "DSP");
  for (auto& [m, mp] : p["modules"].items()) {
    const auto r = s["resources"].find(m);
    const bool has_r = r != s["resources"].end();
    out += fmt::format("  {:<30} {:>9.4f} {:>9.4f} {:>8} {:>8} {:>7} {:>5}\n", m,
                       mp["dynamic_w"].get<double>(), mp["activity_w"].get<double>(),
                       has_r ? fmt::format("{:.0f}", (*r)["lut"].get<double>()) : "",
                       has_r ? fmt::format("{:.0f}", (*r)["ff"].get<double>()) : "",
                       has_r ? std::to_string((*r)["bram18k"].get<int64_t>()) : "",
                       has_r ? std::to_string((*r)["dsp"].get<int64_t>()) : "");
  }
  out += fmt::format("  {:<30} {:>9.4f}\n", "PS7 + clocking + other PL", p["fixed_w"].get<double>());
  return out;
}

}  // namespace edflow::power
