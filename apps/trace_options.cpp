#include "apps/trace_options.h"

#include <cmath>

#include <fmt/format.h>

namespace edflow::app {

static sim::Tick us_to_ticks(double us, const char* option) {
  if (!(us >= 0 && us <= 1e12))
    throw CLI::ValidationError(option, fmt::format("{:g} us is outside [0, 1e12] us", us));
  return static_cast<sim::Tick>(std::llround(us * 1e6));
}

void add_trace_options(CLI::App& sub, sim::TraceOptions& t) {
  sub.add_option("--timeline", t.timeline,
                 "write a Chrome/Perfetto trace-event JSON of the run here (a track per PE, FIFO "
                 "levels, drops, rotations, register writes; open in ui.perfetto.dev)");
  sub.add_option("--vcd", t.vcd,
                 "write a value change dump here (FIFO levels, PE state, counts of drops and "
                 "rotations, register values; GTKWave)");
  sub.add_option("--dot", t.dot, "write the PE/FIFO graph with depths and measured occupancy (Graphviz DOT)");
  sub.add_option_function<double>("--trace-from-us", [&t](double us) { t.from = us_to_ticks(us, "--trace-from-us"); },
                                  "traces start at this simulated time, us (default 0)");
  sub.add_option_function<double>("--trace-to-us", [&t](double us) { t.to = us_to_ticks(us, "--trace-to-us"); },
                                  "traces end at this simulated time, us (default: the run's end)");
  sub.add_option("--trace-max-records", t.max_records,
                 "at most this many events (timeline) or value changes (VCD) per trace; the file "
                 "says when it was cut (default 2000000)")
      ->check(CLI::Range(uint64_t{1}, uint64_t{1} << 40));
  sub.add_option("--series", t.series,
                 "write per-window series here (CSV: FIFO occupancy max/mean, PE items and "
                 "throughput, drops, skips, rotations per window; also in the report)");
  sub.add_option_function<double>("--series-window-us", [&t](double us) {
    t.series_window = us_to_ticks(us, "--series-window-us");
    if (t.series_window == 0) throw CLI::ValidationError("--series-window-us", "must be above 0");
  }, "window of --series, us of simulated time (default 1000)");
  sub.add_option("--vcd-signals", t.signals,
                 "VCD signals to record: glob patterns over hierarchical names, e.g. "
                 "'top.edflow.abmof*' '*.level' (repeatable; default all)");
}

}  // namespace edflow::app
