// Power = static + idle (clock tree and always-toggling control, per
// resource x clock) + sum over actions (count x energy) / time, per module,
// with the fixed blocks the model has no activity for (the PS) added from
// the profile. Every figure traces to a profile entry or a count.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "power/activity.h"
#include "power/profile.h"
#include "power/resources.h"

namespace edflow::power {

struct ModulePower {
  std::string module;
  double idle_w = 0;    // clock + idle control (resource-proportional)
  double action_w = 0;  // activity-proportional
  double static_w = 0;  // leakage of the resources used (ASIC); FPGA: device-wide
  ActionCounts per_action_w{};
  double dynamic_w() const { return idle_w + action_w; }
};

struct PowerEstimate {
  std::string profile;
  double seconds = 0, clock_mhz = 0;
  uint64_t events_in = 0, flow_vectors = 0;  // of the activity estimated
  std::vector<ModulePower> modules;  // IPs ("aer", "sfast", "abmof", "usb", ...), then "ip.pe"
  double fixed_w = 0;                // PS7 + clocking + other PL (profile, x calibration.fixed)
  double ps7_w = 0, clocking_w = 0, other_pl_w = 0;  // its parts
  double device_static_w = 0;
  double edflow_dynamic_w = 0;       // SFAST + ABMOF (Fig. 6.20's "EDFLOW IP")
  double total_dynamic_w = 0;        // every module + fixed (Fig. 6.20's total)
  double activity_w = 0, idle_w = 0;
  double energy_per_event_j = 0, energy_per_flow_vector_j = 0;  // EDFLOW dynamic energy
  double activity_energy_per_event_j = 0;  // EDFLOW activity part only: the marginal cost
  const ModulePower& at(const std::string& module) const;
  nlohmann::json to_json() const;
};

PowerEstimate estimate_power(const TechProfile& profile, const ResourceTable& resources,
                             const Activity& activity, double clock_mhz);

// Power over time, one estimate per window: feed the counts of each window
// in turn (add_window: a timed run's bucketed counters, run_timeline.h) or
// cumulative snapshots at window ends (add_snapshot: each window is the
// delta to the previous one). CSV for pandas, one row per window; see
// csv() for the columns.
class PowerTimeSeries {
 public:
  PowerTimeSeries(const TechProfile& profile, const ResourceTable& resources, double clock_mhz)
      : profile_(profile), resources_(resources), clock_mhz_(clock_mhz) {}
  void add_window(const Activity& window);  // starts where the previous one ended
  void add_snapshot(const Activity& cumulative);
  const std::vector<PowerEstimate>& windows() const { return windows_; }
  const std::vector<double>& starts() const { return starts_; }
  std::string csv() const;

 private:
  TechProfile profile_;
  ResourceTable resources_;
  double clock_mhz_;
  Activity last_;
  double end_ = 0;
  std::vector<double> starts_;
  std::vector<PowerEstimate> windows_;
};

}  // namespace edflow::power
