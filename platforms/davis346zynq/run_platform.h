// One replay of a recording through the virtual camera, from the command
// line's request to the report.
#pragma once
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/event_stream.h"
#include "io/replay_filter.h"
#include "platforms/davis346zynq/camera_params.h"
#include "sim/stat_windows.h"
#include "sim/trace_window.h"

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
  std::string host_flow;                 // the host's events with their result words (CSV), optional
  bool console = false;                  // the A.5 firmware console on this terminal
  std::string console_script;            // console keystrokes at simulated times (file)
  int bridge_port = -1;                  // >= 0: AXI4-Lite socket bridge (docs/bridge.md)
  // Play mode at boot (thesis A.5): "live" (the sensor replays `input`) or
  // "sd" (SD-card playback: the PS pushes the card's files into the PL).
  std::string play_mode = "live";
  // The SD card's files (file 0, 1, ...). Empty with play_mode "sd": the
  // card holds `input` and the sensor sees nothing.
  std::vector<std::string> sd_files;
  std::string usb_control;               // host control transfers on EP0 (usb_control_script.h)
  // The PS firmware: "" the shipped ARM ELF when it was built, else the
  // host-compiled one; "host" the host-compiled one; else an ELF to run.
  std::string firmware;
  std::string vga_frames;                // directory for the VGA path's frames (PNG), optional
  std::string vga_mode = "slice";        // slice | ts | flow (EventStreamToConstantCntFrameStream)
  std::string rows_output;               // per-event results in the golden layout, optional
  std::string record_work;               // the back end's work trace (work_recording.h), optional
  bool progress = true;
  double max_wall_s = 0;  // > 0: stop as if interrupted after this much wall time (watchdog)
  std::string tool_version;
  sim::WindowSpec stat_windows;          // length > 0: bucket these counters per window (power over time)
  sim::TraceOptions trace;               // --timeline, --vcd (sim/trace_session.h)
  // Tests: the DVS state machine answers its FIFO-full check by search
  // (DvsStateMachine::FullCheck::Search), to compare with the fast form.
  bool dvs_full_check_by_search = false;
};

struct RunResult {
  nlohmann::json report;
  bool ok = true;          // false: deadlock or input error
  std::string error;       // one line, when !ok
  std::string short_input;  // the recording gave no event or fewer than it declares (io::short_input)
  sim::WindowedStats windows;  // the bucketed counters, when stat_windows was given
  // What each statistics group's counters cost (sim/power_decl.h), for --power.
  std::map<std::string, sim::PowerDecl> power;
};

RunResult run_platform(const RunRequest& req);

// The effective configuration with defaults and descriptions (no run).
nlohmann::json platform_parameters();
// The tree after the given variant, file, sensor and --set (no run): as
// JSON (the report's config section) and as TOML that -c reads back.
nlohmann::json parameter_tree_json(const ParamSources& src = {});
std::string parameter_tree_toml(const ParamSources& src = {});

}  // namespace edflow::davis
