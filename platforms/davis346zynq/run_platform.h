// One replay of a recording through the virtual camera, from the command
// line's request to the report.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/event_stream.h"
#include "io/replay_filter.h"
#include "sim/stat_windows.h"

namespace edflow::davis {

struct RunRequest {
  std::string input;                     // a file, or
  std::string generate;                  // a generated stream (stream_generator.h)
  io::ReaderOptions reader;
  io::ReplayOptions replay;
  std::string variant = "as-built";      // or "thesis": the starting point before overrides
  std::string config_file;               // TOML, optional
  std::vector<std::string> assignments;  // --set name=value
  std::string sensor;                    // "WxH": the sensor the IPs are built for (--sensor)
  std::string host_output;               // file the host writes, optional
  bool console = false;                  // the A.5 firmware console on this terminal
  std::string console_script;            // console keystrokes at simulated times (file)
  int bridge_port = -1;                  // >= 0: AXI4-Lite socket bridge (docs/bridge.md)
  std::string rows_output;               // per-event results in the golden layout, optional
  bool progress = true;
  std::string tool_version;
  sim::WindowSpec stat_windows;          // length > 0: bucket these counters per window (power over time)
};

struct RunResult {
  nlohmann::json report;
  bool ok = true;          // false: deadlock or input error
  std::string error;       // one line, when !ok
  sim::WindowedStats windows;  // the bucketed counters, when stat_windows was given
};

RunResult run_platform(const RunRequest& req);

// The effective configuration with defaults and descriptions (no run).
nlohmann::json platform_parameters();

}  // namespace edflow::davis
