// Power per --series window (`run --series FILE --power`): the counters the
// power model reads are bucketed by the simulated time of each action
// (sim/stat_windows.h, as for --power-timeline), and each series window is
// priced like the whole run (power/run_timeline.h): static and clock power
// from the resources, activity power from the window's own actions. The
// figures go into the series CSV (block "power" and "power.<module>") and
// into the report's power section ("series"), with the profile's fitted
// calibration factors named as fitted.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "power/estimator.h"
#include "sim/stat_windows.h"

namespace edflow::app {

// The bucket length for windows of `a` and of `b` picoseconds (0: not
// asked): each is a whole number of buckets.
sim::Tick common_window(sim::Tick a, sim::Tick b);

// The same counts in windows of `length` (a multiple of w.length).
sim::WindowedStats coarser_windows(const sim::WindowedStats& w, sim::Tick length);

// The report's power.series: per window the totals and per module the
// activity, clock and static power; `calibration` is the profile's.
nlohmann::json series_power_json(const power::PowerTimeSeries& s, double window_us,
                                 const power::Calibration& calibration, const std::string& profile);

// Rewrites the --series CSV (whole or not at all) with each window's power
// rows after its other rows, in the CSV's long form.
void add_power_to_series_csv(const std::string& path, const power::PowerTimeSeries& s, double window_us);

}  // namespace edflow::app
