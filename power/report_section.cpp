#include "power/report_section.h"

#include "common/finding_registry.h"

#include <stdexcept>
#include <tuple>

#include <fmt/format.h>

#include "power/estimator.h"
#include "power/design_config.h"

namespace edflow::power {

RunPowerModel run_power_model(const nlohmann::json& effective, const std::string& profile_name) {
  // The estimate covers SFAST + ABMOF (Table 6.5, Fig. 6.20); EFAST's PEs
  // and timestamp surface have no LUT/FF or energy model, so say so rather
  // than price a design that is not there.
  if (auto it = effective.find("edflow.corner_detector");
      it != effective.end() && (*it)["value"] == "efast")
    throw std::invalid_argument(
        "--power: the power model covers SFAST + ABMOF; EFAST (edflow.corner_detector=efast) has "
        "no resource or power model (its BRAM18K are in the report's output.efast.sae)");
  // The run's own tree, so every parameter that changes the hardware
  // changes the estimate as `edflow-vp resources` prices it.
  const davis::PlatformConfig camera = platform_from_effective(effective);
  const DesignConfig cfg = design_from(camera);
  RunPowerModel m;
  m.profile = load_profile(profile_path(profile_name));
  m.clock_mhz = camera.kernel.clock_mhz;
  m.resources = estimate_resources(cfg, m.profile.calibration);
  const memory::MultiscaleSliceMemory mem(cfg.memory);
  for (int s = 0; s < cfg.memory.scales && s < 8; ++s)
    m.width.abmof_scale[static_cast<size_t>(s)] =
        static_cast<double>(mem.abmof_scale(s).primitives_per_access());
  if (const auto* r = mem.sfast_ram()) m.width.sfast = static_cast<double>(r->primitives_per_access());
  return m;
}

// The modelled modules' resources (ResourceTable::total) against what the
// part has; a resource they alone overrun is a finding (the rest of the
// design, USB FIFO, AXI interconnect, VGA, needs more still).
// Only the resources the profile has a limit for.
static nlohmann::json utilisation(const ResourceTable& resources, const TechProfile& p) {
  nlohmann::json u = nlohmann::json::object(), findings = nlohmann::json::array();
  const Resources used = resources.total();
  const std::tuple<const char*, double, double> rows[] = {
      {"lut", used.lut, p.device.lut},
      {"ff", used.ff, p.device.ff},
      {"bram18k", static_cast<double>(used.bram18k), p.device.bram18k},
      {"dsp", static_cast<double>(used.dsp), p.device.dsp}};
  for (auto [key, n, available] : rows) {
    if (available <= 0) continue;
    u[key] = {{"used", n}, {"available", available}, {"share", n / available}};
    if (n > available)
      findings.push_back({{"code", edflow::finding_info("power.exceeds_device").code},
                          {"place", "top"},
                          {"message", edflow::finding_message("power.exceeds_device", fmt::arg("needed", n),
                                                              fmt::arg("resource", key), fmt::arg("device", p.name),
                                                              fmt::arg("available", available),
                                                              fmt::arg("percent", 100 * n / available))},
                          {"t_us", -1},
                          {"event_index", -1},
                          {"occurrences", 1}});
  }
  if (!findings.empty()) u["findings"] = findings;
  return u;
}

nlohmann::json power_section(const nlohmann::json& stats, const PowerDeclarations& power, double seconds,
                             const nlohmann::json& effective, const std::string& profile_name) {
  const RunPowerModel m = run_power_model(effective, profile_name);
  const Activity a = activity_from_stats(stats, power, seconds, m.width);
  const auto estimate = estimate_power(m.profile, m.resources, a, m.clock_mhz);
  nlohmann::json j;
  j["profile"] = m.profile.to_json();
  j["resources"] = m.resources.to_json();
  const Resources total = m.resources.total();  // the IP rows, once for every reader
  j["resources_total"] = {{"lut", total.lut}, {"ff", total.ff}, {"bram18k", total.bram18k}, {"dsp", total.dsp}};
  j["resources_unmodelled"] = unmodelled_json(false);
  j["power"] = estimate.to_json();
  j["utilisation"] = utilisation(m.resources, m.profile);
  j["activity"] = nlohmann::json::object();
  for (auto& [mod, counts] : a.modules)
    for (size_t i = 0; i < kActions; ++i)
      if (counts[i] != 0) j["activity"][mod][action_name(static_cast<Action>(i))] = counts[i];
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
  if (s.contains("utilisation")) {
    std::string line;
    for (auto& [k, u] : s["utilisation"].items())
      if (k != "findings")
        line += fmt::format("{}{} {:.0f}/{:.0f} ({:.0f} %)", line.empty() ? "" : ", ", k,
                            u["used"].get<double>(), u["available"].get<double>(), 100 * u["share"].get<double>());
    if (!line.empty()) out += "  device use by the modelled IPs: " + line + "\n";
    for (auto& f : s["utilisation"].value("findings", nlohmann::json::array()))
      out += "  FINDING: " + f["message"].get<std::string>() + "\n";
  }
  return out;
}

}  // namespace edflow::power
