// Power over time of a timed platform run (edflow-vp run --power-timeline):
// the run's counters were bucketed by the simulated time of each action
// (sim/stat_windows.h), so each window is priced from the actions that
// happened in it, whatever the temporal decoupling; the mapping and the
// prices are the whole-run figure's (report_section.h).
#pragma once
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "power/estimator.h"
#include "sim/stat_windows.h"

namespace edflow::power {

// Windows [k W, (k+1) W) of simulated time from 0; the last one ends at the
// run's end. Throws std::invalid_argument if the run was not bucketed or
// spans more windows than were kept.
PowerTimeSeries run_power_timeline(const sim::WindowedStats& windows, double simulated_seconds,
                                   const nlohmann::json& effective_config,
                                   const std::string& profile);

}  // namespace edflow::power
