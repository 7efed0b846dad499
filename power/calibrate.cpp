#include "power/calibrate.h"

#include <cmath>
#include <utility>
#include <vector>

#include "power/estimator.h"
#include "power/operating_point.h"
#include "power/thesis_figures.h"

namespace edflow::power {

CalibrationFit fit_calibration(const TechProfile& profile, const DesignConfig& cfg,
                               double clock_mhz) {
  CalibrationFit fit;
  Calibration& c = fit.factors;
  const auto a = abmof_raw(cfg), s = sfast_raw(cfg);
  c.lut_abmof = thesis::kTable65[2].lut / a.lut;
  c.ff_abmof = thesis::kTable65[2].ff / a.ff;
  c.lut_sfast = thesis::kTable65[1].lut / s.lut;
  c.ff_sfast = thesis::kTable65[1].ff / s.ff;
  TechProfile p = profile;
  p.calibration = Calibration{1, 1, 1, c.lut_abmof, c.ff_abmof, c.lut_sfast, c.ff_sfast};
  const auto res = estimate_resources(cfg, p.calibration);
  const auto busy = estimate_power(p, res, operating_activity(cfg, busy_point()), clock_mhz);
  const auto quiet = estimate_power(p, res, operating_activity(cfg, quiet_point()), clock_mhz);
  c.activity = thesis::kActivitySwingW / (busy.activity_w - quiet.activity_w);
  double edflow_act = 0, edflow_idle = 0;
  for (const char* ip : {"sfast", "abmof"}) {
    edflow_act += busy.at(ip).action_w * c.activity;
    edflow_idle += busy.at(ip).idle_w;
  }
  c.idle = (thesis::kEdflowW - edflow_act) / edflow_idle;
  const double modelled = busy.activity_w * c.activity + busy.idle_w * c.idle;
  c.fixed = (thesis::kTotalDynamicW - modelled) / busy.fixed_w;
  const std::vector<std::pair<const char*, double>> all{
      {"activity", c.activity},   {"idle", c.idle},         {"fixed", c.fixed},
      {"lut_abmof", c.lut_abmof}, {"ff_abmof", c.ff_abmof}, {"lut_sfast", c.lut_sfast},
      {"ff_sfast", c.ff_sfast}};
  double worst = -1;
  fit.all_in_range = true;
  for (auto& [name, v] : all) {
    if (!(v >= 0.5 && v <= 2.0)) fit.all_in_range = false;
    const double d = std::fabs(std::log(v));
    if (d > worst) worst = d, fit.worst = name;
  }
  return fit;
}

}  // namespace edflow::power
