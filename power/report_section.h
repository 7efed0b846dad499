// The `power` section of a run report: resources and power from the run's
// own statistics (sim::StatRegistry) over its simulated time, with the
// design parameters taken from the run's effective configuration. The
// platform calls power_section() after a run when --power is given.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "power/activity.h"
#include "power/profile.h"
#include "power/resources.h"

namespace edflow::power {

// What a run's activity is priced with: the profile, the resources and the
// primitives per slice access of the run's design, and its clock.
struct RunPowerModel {
  TechProfile profile;
  ResourceTable resources;
  SliceAccessWidth width;
  double clock_mhz = 100.0;
};
RunPowerModel run_power_model(const nlohmann::json& effective_config, const std::string& profile);

// stats: sim::StatRegistry::instance().to_json() (the report's "stats");
// power: its groups' declarations (StatRegistry::power_declarations()).
nlohmann::json power_section(const nlohmann::json& stats, const PowerDeclarations& power,
                             double simulated_seconds,
                             const nlohmann::json& effective_config,
                             const std::string& profile = "xc7z100-1");

// A few terminal lines: per-module power beside the resource table.
std::string power_summary(const nlohmann::json& section);

}  // namespace edflow::power
