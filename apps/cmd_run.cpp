// edflow-vp run: replay a recording through the virtual DAVIS346Zynq.
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "apps/command.h"
#include "apps/series_power.h"
#include "apps/trace_options.h"
#include "common/output_file.h"
#include "common/output_guard.h"
#include "platforms/davis346zynq/run_platform.h"
#include "power/activity.h"
#include "power/report_section.h"
#include "power/run_timeline.h"
#include "sim/report.h"
#include "sim/trace_dot.h"

namespace {

struct RunOptions {
  edflow::davis::RunRequest req;
  std::string report;
  std::string platform = "davis346zynq";
  std::string crop;
  bool quiet = false;
  bool allow_short = false;  // --allow-short: an input with no event, or fewer than declared, is fine
  bool power = false;  // --power: add the power/resource section (power/)
  std::string power_profile = "xc7z100-1";
  std::string power_timeline;     // --power-timeline: power per window of simulated time, CSV
  double power_window_us = 1000;  // its window length
};

// --power-window-us as whole picoseconds, the unit the counters bucket in.
edflow::sim::Tick window_ticks(double us) {
  if (!(us >= 1 && us <= 1e9))
    throw std::invalid_argument(
        fmt::format("--power-window-us {:g}: the window must be between 1 us and 1e9 us", us));
  return static_cast<edflow::sim::Tick>(std::llround(us * 1e6));
}

// Power per window of the run (--power-timeline), noted in the report's
// power section; an error (too many windows) is kept for after the report.
std::optional<edflow::power::PowerTimeSeries> power_timeline(const RunOptions& o,
                                                             edflow::davis::RunResult& r,
                                                             std::string* error) {
  try {
    auto series = edflow::power::run_power_timeline(
        edflow::app::coarser_windows(r.windows, window_ticks(o.power_window_us)),
        r.report["run"]["simulated_time_s"].get<double>(), r.report["config"], o.power_profile);
    r.report["power"]["timeline"] = {{"path", o.power_timeline},
                                     {"window_us", o.power_window_us},
                                     {"windows", series.windows().size()}};
    return series;
  } catch (const std::invalid_argument& e) {
    *error = e.what();
    return std::nullopt;
  }
}

// Power per --series window (apps/series_power.h) into the report; the
// series CSV gains it after the report is written. An error is kept as above.
std::optional<edflow::power::PowerTimeSeries> series_power(const RunOptions& o, edflow::davis::RunResult& r,
                                                           std::string* error) {
  const auto& trace = o.req.trace;
  const double window_us = static_cast<double>(trace.series_window) / edflow::sim::kPsPerUs;
  try {
    auto series = edflow::power::run_power_timeline(edflow::app::coarser_windows(r.windows, trace.series_window),
                                                    r.report["run"]["simulated_time_s"].get<double>(),
                                                    r.report["config"], o.power_profile);
    r.report["power"]["series"] = edflow::app::series_power_json(
        series, window_us, edflow::power::run_power_model(r.report["config"], o.power_profile).profile.calibration,
        o.power_profile);
    return series;
  } catch (const std::invalid_argument& e) {
    *error = fmt::format("--series with --power: {} (the series' windows are priced too; give a longer "
                         "--series-window-us)", e.what());
    return std::nullopt;
  }
}

// Every file the run reads or writes, checked before it starts: an output
// that is an input or another output, or that cannot be written, is found
// now and not after the whole simulation.
void check_paths(const RunOptions& o) {
  edflow::output::PathCheck c;
  c.input(o.req.input, "--input").input(o.req.config_file, "--config");
  c.input(o.req.console_script, "--script").input(o.req.usb_control, "--usb-control");
  c.input(o.power_profile, "--power-profile");
  if (o.req.firmware != "host") c.input(o.req.firmware, "--firmware");
  for (const auto& f : o.req.sd_files) c.input(f, "--sd-file");
  c.output(o.report, "--report").output(o.req.rows_output, "--rows");
  c.output(o.req.host_output, "--host-output").output(o.req.host_flow, "--host-flow");
  c.output(o.req.record_work, "--record-work");
  c.output(o.power_timeline, "--power-timeline");
  c.output_folder(o.req.vga_frames, "--vga-frames");
  c.check();
}

std::function<int()> setup(CLI::App& sub) {
  auto o = std::make_shared<RunOptions>();
  auto* input = sub.add_option("--input,-i", o->req.input, "recording to replay (any supported format)");
  auto* gen = sub.add_option("--generate", o->req.generate,
                             "generate the stream instead: random|rows|row[:rate_meps=R,events=N,seed=S,width=W,height=H]");
  input->excludes(gen);
  sub.add_option("--report,-r", o->report, "write the JSON report here");
  sub.add_option("--platform", o->platform, "platform to build")->check(CLI::IsMember({"davis346zynq"}));
  sub.add_option("--variant", o->req.variant, "starting point: as-built (default) or thesis")
      ->check(CLI::IsMember({"as-built", "thesis"}));
  sub.add_option("--config,-c", o->req.config_file, "TOML file of parameters");
  sub.add_flag("--console", o->req.console,
               "run the PS firmware with its A.5 console on this terminal (paced to real time)");
  sub.add_option("--script", o->req.console_script,
                 "run the PS firmware with console keystrokes at simulated times from this file");
  sub.add_option("--bridge", o->req.bridge_port,
                 "run the PS firmware and serve the AXI4-Lite bridge on this loopback port "
                 "(1-65535, or 0: any free port)")
      ->check(CLI::Range(0, 65535));
  sub.add_option("--firmware", o->req.firmware,
                 "the PS firmware: an ARM ELF to run on the Cortex-A9 simulator, or 'host' for the "
                 "host-compiled build (default: the shipped ELF when built, else host)");
  sub.add_option("--play-mode", o->req.play_mode,
                 "play mode at boot: live (the sensor replays --input) or sd (SD-card playback: the "
                 "PS pushes the card's files, --input by default, into the PL)")
      ->check(CLI::IsMember({"live", "sd"}));
  sub.add_option("--sd-file", o->req.sd_files,
                 "a file on the virtual SD card (repeatable: file 0, 1, ...; console 'x' selects)");
  sub.add_option("--usb-control", o->req.usb_control,
                 "host USB EP0 vendor requests at simulated times from this file "
                 "(at 150 ms write sfast.config 0x504 / at 2 ms read abmof.area_threshold)");
  sub.add_option("--vga-frames", o->req.vga_frames,
                 "write the VGA path's frames (PNG, vga.frame_ms each) here while the display mode "
                 "sends events to VGA (console 'd')");
  sub.add_option("--vga-mode", o->req.vga_mode, "VGA frame content: slice (event counts), ts "
                                                "(latest timestamp) or flow (EDFLOW result)")
      ->check(CLI::IsMember({"slice", "ts", "flow"}));
  sub.add_option("--set", o->req.assignments, "parameter override name=value (repeatable)");
  sub.add_option("--rows", o->req.rows_output,
                 "write per-event SFAST/ABMOF results (golden layout: i,sfast_corner,abmof_word,...)");
  sub.add_option("--host-output", o->req.host_output, "file the virtual host writes what USB delivered");
  sub.add_option("--record-work", o->req.record_work,
                 "write the back end's work trace here, for edflow-vp retime (docs/fifo_sizing.md)");
  sub.add_option("--host-flow", o->req.host_flow,
                 "CSV of what the host received: t_us,x,y,p,abmof_word per event (for accuracy --host)");
  sub.add_option("--time-scale", o->req.replay.time_scale, "replay N times faster (>1) or slower (<1)");
  sub.add_option("--from", o->req.replay.from_us, "start, us after the first event");
  sub.add_option_function<int64_t>("--to", [o](int64_t v) { o->req.replay.to_us = v; },
                                   "end, us after the first event");
  sub.add_option("--crop", o->crop, "X,Y,WIDTH,HEIGHT: replay only this window");
  sub.add_option("--rate-cap", o->req.replay.rate_cap_eps, "cap the input rate, events/s");
  sub.add_option("--sensor", o->req.sensor,
                 "WxH: build the EDFLOW IPs for this sensor (slice memories and address width "
                 "follow; default 346x260, the DAVIS346)");
  // The size goes to the reader (a file without one, or a wrong one) and
  // to the replay (its sensor).
  sub.add_option_function<uint16_t>("--width", [o](uint16_t v) { o->req.replay.width = o->req.reader.width = v; },
                                    "sensor width: for the reader (a file without a size) and the replay");
  sub.add_option_function<uint16_t>("--height", [o](uint16_t v) { o->req.replay.height = o->req.reader.height = v; },
                                    "sensor height: for the reader and the replay");
  sub.add_option_function<std::string>("--chip", [o](const std::string& v) { o->req.reader.chip = v; },
                                       "AEDAT 2.0: jAER chip, e.g. DAVIS346 (overrides # AEChip:)");
  sub.add_flag("--skip-bad-events", [o](int64_t) { o->req.reader.policy = edflow::io::BadDataPolicy::SkipAndCount; },
               "skip and count out-of-range or backward events instead of stopping");
  sub.add_flag("--power", o->power, "estimate power and resources from the run's activity");
  sub.add_option("--power-profile", o->power_profile,
                 "technology profile for --power (power/profiles: xc7z100-1, asic-28nm, or a path)");
  auto* timeline_option = sub.add_option("--power-timeline", o->power_timeline,
                                         "write power per window of simulated time here (CSV; implies --power)");
  sub.add_option("--power-window-us", o->power_window_us,
                 "window length for --power-timeline, us of simulated time (default 1000)")
      ->needs(timeline_option);
  edflow::app::add_trace_options(sub, o->req.trace);
  sub.add_flag("--quiet,-q", o->quiet, "no progress or summary on the terminal");
  sub.add_flag("--allow-short", o->allow_short,
               "exit 0 for an input with no event, or fewer than it declares (default: exit 1)");
  sub.add_option("--max-wall-s", o->req.max_wall_s,
                 "watchdog: after S seconds of wall time stop as on Ctrl-C (report marked interrupted, "
                 "reason watchdog; exit 124)");
  return [o]() {
    if (o->req.input.empty() && o->req.generate.empty())
      throw std::invalid_argument("give --input FILE or --generate PATTERN");
    if (!(o->req.max_wall_s >= 0 && o->req.max_wall_s <= 1e9))  // NaN too
      throw std::invalid_argument(fmt::format("--max-wall-s {}: expected seconds in [0, 1e9]", o->req.max_wall_s));
    o->req.progress = !o->quiet;
    o->req.tool_version = EDFLOW_VP_VERSION;
    if (!o->crop.empty()) o->req.replay.crop = edflow::io::parse_crop(o->crop);
    check_paths(*o);
    if (!o->power_timeline.empty()) o->power = true;
    // Power over time, per --power-timeline window and per --series window
    // with --power: the counters bucketed at a length both are made of.
    const edflow::sim::Tick power_window = o->power_timeline.empty() ? 0 : window_ticks(o->power_window_us);
    const edflow::sim::Tick series_window = o->power && !o->req.trace.series.empty() ? o->req.trace.series_window : 0;
    if (power_window || series_window)
      o->req.stat_windows = {edflow::app::common_window(power_window, series_window), edflow::power::counters_read()};
    auto result = edflow::davis::run_platform(o->req);
    if (o->power) {
      auto& power = result.report["power"] = edflow::power::power_section(
          result.report["stats"], result.power, result.report["run"]["simulated_time_s"].get<double>(),
          result.report["config"], o->power_profile);
      // A design too large for the part is a finding of the run.
      for (const auto& f : power["utilisation"].value("findings", nlohmann::json::array()))
        result.report["findings"].push_back(f);
    }
    std::string timeline_error;
    std::optional<edflow::power::PowerTimeSeries> timeline;
    if (!o->power_timeline.empty() && result.ok) timeline = power_timeline(*o, result, &timeline_error);
    std::optional<edflow::power::PowerTimeSeries> series;
    if (series_window && result.ok && timeline_error.empty()) series = series_power(*o, result, &timeline_error);
    if (!o->report.empty()) edflow::sim::write_report(o->report, result.report);
    if (!o->req.trace.dot.empty()) edflow::sim::write_dot(o->req.trace.dot, result.report);
    if (!o->quiet) std::cout << edflow::sim::human_summary(result.report);
    if (!o->quiet && result.report.contains("power"))
      std::cout << edflow::power::power_summary(result.report["power"]);
    if (timeline) {
      edflow::output::write_file(o->power_timeline, timeline->csv());
      if (!o->quiet)
        std::cout << fmt::format("  power timeline: {} windows of {:g} us -> {}\n",
                                 timeline->windows().size(), o->power_window_us, o->power_timeline);
    }
    if (series) edflow::app::add_power_to_series_csv(o->req.trace.series, *series, series_window / 1e6);
    if (!timeline_error.empty()) {  // the report is written: the run is not lost
      std::cerr << "edflow-vp: error: " << timeline_error << "\n";
      return 1;
    }
    if (!result.ok) {
      std::cerr << "edflow-vp: error: " << result.error << "\n";
      return 1;
    }
    const auto& run = result.report["run"];
    if (run["status"] == "interrupted") return run["stop"]["reason"] == "watchdog" ? 124 : 130;
    if (!result.short_input.empty()) {  // the report is written: the run is not lost
      std::cerr << "edflow-vp: " << (o->allow_short ? "warning: " : "error: ") << result.short_input
                << (o->allow_short ? "\n" : " (--allow-short accepts it)\n");
      if (!o->allow_short) return 1;
    }
    return 0;
  };
}

const edflow::app::RegisterCommand reg{"run", "replay a recording through the virtual camera", setup};

}  // namespace
