// A technology profile: energy per action, idle (clock tree and always-
// toggling control) power per resource, static power, fixed blocks outside
// the model (the PS), and the calibration factors, read from a TOML file the
// user can edit (power/profiles/). Strict (STYLE.md 7): every entry must be
// there, be a number and not be negative, and no unknown entry is allowed;
// the error names the entry.
#pragma once
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "power/activity.h"

namespace edflow::power {

struct PerResource {
  double lut = 0, ff = 0, bram18k = 0, dsp = 0;
};

struct Calibration {
  double activity = 1;  // x every energy per action
  double idle = 1;      // x idle (clock + control) power of the modelled IPs
  double fixed = 1;     // x the fixed blocks (PS, clocking, other PL)
  double lut_abmof = 1, ff_abmof = 1, lut_sfast = 1, ff_sfast = 1;  // resource formulas
};

struct TechProfile {
  std::string name;
  std::string technology;
  ActionCounts energy_pj{};   // [energy_pj], per action
  PerResource idle_uw_per_mhz;  // [idle_uw_per_mhz]
  PerResource static_uw;        // [static_uw], leakage per resource used
  double device_static_w = 0;   // [static_uw] device_w: leakage of the whole die
  double ps7_w = 0, clocking_w = 0, other_pl_w = 0;  // [fixed_dynamic_w]
  PerResource device;           // [device]: what the part has (0: no limit, an ASIC)
  Calibration calibration;      // [calibration]
  nlohmann::json to_json() const;
};

// Throws std::invalid_argument naming the file and the entry.
TechProfile parse_profile(const std::string& toml_text, const std::string& where);
TechProfile load_profile(const std::string& path);
// power/profiles/<name>.toml of the source tree, or a path as given.
std::string profile_path(const std::string& name_or_path);

}  // namespace edflow::power
