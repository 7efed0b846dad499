// Fits the profile's calibration factors to the thesis (power/thesis_figures.h):
//   lut_/ff_abmof, lut_/ff_sfast: Table 6.5 / raw formula totals;
//   activity: the activity swing busy - quiet = 0.40 W (Fig. 6.20 caption);
//   idle:     EDFLOW IP at the busy point = 1.03 W;
//   fixed:    total on-chip dynamic at the busy point = 2.96 W.
// Solved in that order (each equation has one unknown left). The profile
// keeps the result; `edflow-vp resources --calibrate` prints it.
#pragma once
#include <string>

#include "power/profile.h"
#include "power/resources.h"

namespace edflow::power {

struct CalibrationFit {
  Calibration factors;
  std::string worst;  // the factor furthest from 1 (log scale)
  bool all_in_range = false;  // every factor in [0.5, 2]
};

CalibrationFit fit_calibration(const TechProfile& profile, const DesignConfig& cfg, double clock_mhz);

}  // namespace edflow::power
