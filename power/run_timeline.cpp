#include "power/run_timeline.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "power/report_section.h"

namespace edflow::power {

PowerTimeSeries run_power_timeline(const sim::WindowedStats& w, double seconds,
                                   const nlohmann::json& effective, const std::string& profile) {
  if (w.length == 0) throw std::invalid_argument("power timeline: the run's counters were not bucketed");
  const double window_s = static_cast<double>(w.length) * 1e-12;
  const auto n = std::max<uint64_t>(1, static_cast<uint64_t>(std::ceil(seconds / window_s - 1e-9)));
  if (w.overflow || n > w.max_windows)
    throw std::invalid_argument(fmt::format(
        "power timeline: the run spans more than {} windows of {:g} us; give a longer "
        "--power-window-us",
        w.max_windows, window_s * 1e6));
  const RunPowerModel m = run_power_model(effective, profile);
  PowerTimeSeries series(m.profile, m.resources, m.clock_mhz);
  WindowedActivity activity(w, m.width);
  for (uint64_t k = 0; k < n; ++k) {
    const bool last = k + 1 == n;
    const double span = last ? seconds - static_cast<double>(k) * window_s : window_s;
    series.add_window(activity.next(span, last));
  }
  return series;
}

}  // namespace edflow::power
