#include "platforms/davis346zynq/run_platform.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>

#include "platforms/davis346zynq/davis346zynq.h"
#include "platforms/davis346zynq/ps_attach.h"
#include "platforms/davis346zynq/stream_generator.h"
#include "reference/golden_row.h"
#include "reference/slice_geometry.h"
#include "platforms/davis346zynq/vga_output.h"
#include "sim/config_binder.h"
#include "sim/interrupt.h"
#include "sim/progress.h"
#include "sim/run.h"
#include "sim/stats.h"

namespace edflow::davis {

static void configure(PlatformConfig& cfg, PsConfig& ps, sim::ConfigBinder& binder,
                      const RunRequest& req) {
  if (req.variant == "thesis") cfg.edflow = EdflowConfig::thesis();
  else if (req.variant != "as-built")
    throw std::invalid_argument("--variant: '" + req.variant + "' is not as-built or thesis");
  binder.bind(cfg);
  binder.bind(ps);
  if (!req.config_file.empty()) binder.load_toml(req.config_file);
  // Re-building the IPs for another sensor: slice memories and address
  // widths follow from their sensor size (slice_geometry.h).
  if (!req.sensor.empty())
    for (auto& a : ref::sensor_assignments(req.sensor, "--sensor")) binder.set_assignment(a);
  for (auto& a : req.assignments) binder.set_assignment(a);
  cfg.validate();
}

nlohmann::json platform_parameters() {
  PlatformConfig cfg;
  sim::ConfigBinder binder;
  PsConfig ps;
  binder.bind(cfg);
  binder.bind(ps);
  return binder.effective();
}

// A recording from a larger sensor than the IPs are built for: the events
// beyond the slice memories are lost inside the IPs (their out-of-range
// findings say where), which is worth one clear sentence at the top.
static std::optional<Finding> sensor_mismatch(const io::StreamInfo& info, const PlatformConfig& cfg) {
  const auto& a = cfg.edflow.abmof;
  if (!cfg.edflow_enabled || info.width == 0 || info.height == 0) return std::nullopt;
  if (info.width <= a.sensor_width && info.height <= a.sensor_height) return std::nullopt;
  Finding f;
  f.code = "platform.sensor_larger_than_ip";
  f.place = "top.edflow";
  f.message = "the input is " + std::to_string(info.width) + "x" + std::to_string(info.height) +
              " but the EDFLOW IPs are built for " + std::to_string(a.sensor_width.get()) + "x" +
              std::to_string(a.sensor_height.get()) +
              ": events beyond that get no corner or flow; --sensor " +
              std::to_string(info.width) + "x" + std::to_string(info.height) +
              " rebuilds the IPs for it";
  return f;
}
namespace {

// The sensor of a camera in SD-card playback with nothing live to replay:
// no events, the SD recording's sensor description.
class NoLiveEvents final : public io::EventReader {
 public:
  explicit NoLiveEvents(io::StreamInfo info) : info_(std::move(info)) {}
  size_t read(std::span<Event>) override { return 0; }
  const io::StreamInfo& info() const override { return info_; }
  const io::ReaderCounts& counts() const override { return counts_; }

 private:
  io::StreamInfo info_;
  io::ReaderCounts counts_;
};

}  // namespace

RunResult run_platform(const RunRequest& req) {
  PlatformConfig cfg;
  sim::ConfigBinder binder;
  PsConfig ps_cfg;
  configure(cfg, ps_cfg, binder, req);

  if (req.play_mode != "live" && req.play_mode != "sd")
    throw std::invalid_argument("--play-mode: '" + req.play_mode + "' is not live or sd");
  const bool sd_holds_input = req.play_mode == "sd" && req.sd_files.empty();
  if (sd_holds_input && req.input.empty())
    throw std::invalid_argument("--play-mode sd: the SD card needs a recording: --input FILE or --sd-file FILE");
  std::vector<std::string> sd_files = sd_holds_input ? std::vector<std::string>{req.input} : req.sd_files;
  std::unique_ptr<io::EventReader> source;
  if (!req.generate.empty()) source = std::make_unique<StreamGenerator>(req.generate);
  else if (sd_holds_input) source = std::make_unique<NoLiveEvents>(io::open_reader(req.input, req.reader)->info());
  else source = io::open_reader(req.input, req.reader);
  auto reader = std::make_unique<io::ReplayFilter>(std::move(source), req.replay);
  std::unique_ptr<io::EventWriter> host_out;
  if (!req.host_output.empty()) {
    io::StreamInfo info = reader->info();
    host_out = io::open_writer(req.host_output, info);
  }
  sim::Progress progress(req.progress && sim::Progress::stderr_is_terminal());
  sim::install_interrupt_handler();

  // Counters created during elaboration bucket per window from here on.
  struct WindowsOn {
    explicit WindowsOn(const sim::WindowSpec& s) { sim::StatRegistry::instance().enable_windows(s); }
    ~WindowsOn() { sim::StatRegistry::instance().disable_windows(); }
  } windows_on(req.stat_windows);
  Davis346Zynq top("top", cfg, *reader, std::move(host_out), &progress);
  PsRunOptions ps_opt;
  ps_opt.console = req.console;
  ps_opt.script = req.console_script;
  ps_opt.bridge_port = req.bridge_port;
  ps_opt.sd_files = sd_files;
  ps_opt.boot_playback = req.play_mode == "sd";
  ps_opt.reader = req.reader;
  ps_opt.replay = req.replay;
  ps_opt.usb_control = req.usb_control;
  auto ps = attach_ps(top, ps_cfg, cfg.kernel.clock_mhz, ps_opt);
  std::unique_ptr<VgaOutput> vga;
  if (!req.vga_frames.empty()) {
    // The frame covers the sensor: the file's, else the one the IPs are built for.
    const io::StreamInfo info = reader->info();
    const int width = info.width ? info.width : cfg.edflow.abmof.sensor_width.get();
    const int height = info.height ? info.height : cfg.edflow.abmof.sensor_height.get();
    const auto frame_us = static_cast<int64_t>(std::llround(cfg.vga_frame_ms * 1000.0));
    vga = std::make_unique<VgaOutput>(
        std::make_unique<EventStreamToConstantCntFrameStream>(req.vga_frames, width, height, frame_us,
                                                              parse_vga_frame_mode(req.vga_mode)),
        top.pl_registers(), ps ? &ps->subsystem().ps().local() : nullptr, frame_us);
    top.packer().set_tap([&vga](const pe::EdflowToken& tok, sim::Tick t) { vga->tap(tok, t); });
  }
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> rows(nullptr, &std::fclose);
  if (!req.rows_output.empty()) {
    rows.reset(std::fopen(req.rows_output.c_str(), "w"));
    if (!rows) throw std::runtime_error("cannot write " + req.rows_output);
    std::fputs(ref::kGoldenRowHeader, rows.get());
    top.packer().record_rows(rows.get());
  }
  const auto quantum = static_cast<sim::Tick>(cfg.kernel.quantum_us * sim::kPsPerUs);
  sim::RunOutcome outcome = sim::run_to_completion(quantum);
  progress.finish();
  top.host().close();
  if (vga) vga->finish();

  sim::ReportInput in;
  in.command = "run";
  in.tool_version = req.tool_version;
  in.input_path = req.input;
  in.input_format = io::to_string(reader->info().format);
  in.config = binder.effective();
  in.config["variant"] = req.variant;
  in.events_in = top.sensor().events_read() + (top.generator() ? top.generator()->events() : 0);
  in.interrupted = top.sensor().stopped_by_interrupt();
  in.outcome = outcome;
  in.drops = top.drops();
  in.findings = top.findings();
  if (auto f = sensor_mismatch(reader->info(), cfg)) in.findings.push_back(*f);
  const auto& rc = reader->replay_counts();
  in.extra["replay"] = {{"read", rc.read},          {"passed", rc.passed},
                        {"before_window", rc.before_window}, {"outside_crop", rc.outside_crop},
                        {"outside_sensor", rc.outside_sensor}, {"rate_dropped", rc.rate_dropped},
                        {"rate_delayed", rc.rate_delayed}};
  if (auto* ip = top.edflow()) {
    in.extra["registers"] = ip->status_json();
    if (cfg.edflow.efast()) in.extra["efast"] = ip->efast_json();
  }
  if (ps) in.extra["ps"] = ps->report();
  if (vga) in.extra["vga"] = vga->report();
  if (top.playback_enabled()) {
    const sim::Tick first = top.multiplexer().first_playback_at();
    in.extra["play_mode"] = {
        {"boot", req.play_mode},
        {"live_events", top.multiplexer().live_events()},
        {"playback_events", top.multiplexer().playback_events()},
        {"first_playback_us", first == sim::kNever ? nlohmann::json(nullptr)
                                                   : nlohmann::json(static_cast<double>(first) / sim::kPsPerUs)}};
  }
  in.extra["host"] = {{"events", top.host().events()},
                      {"latency_us", {{"p50", top.host().latency().percentile(0.5)},
                                      {"p95", top.host().latency().percentile(0.95)},
                                      {"p99", top.host().latency().percentile(0.99)},
                                      {"max", top.host().latency().max()}}}};
  RunResult result;
  result.report = sim::build_report(in);
  if (req.stat_windows.length) result.windows = sim::StatRegistry::instance().windowed();
  const auto input_error = [&result](const std::string& what) {
    result.ok = false;
    result.error = what;
    result.report["run"]["status"] = "input_error";
    result.report["run"]["error"] = what;
  };
  if (auto err = top.sensor().error()) {
    try {
      std::rethrow_exception(err);
    } catch (const std::exception& e) {
      input_error(e.what());
    }
  } else if (ps && !ps->sd_error().empty()) {
    input_error("SD card: " + ps->sd_error());
  } else if (outcome.deadlock) {
    result.ok = false;
    result.error = outcome.deadlock_message();
  }
  // Only a recording read to its end can be short (not one a --to window or
  // an interrupt stopped early).
  if (result.ok && !in.interrupted && !rc.reached_window_end && req.generate.empty() && !sd_holds_input)
    result.short_input = io::short_input(*reader);
  return result;
}

}  // namespace edflow::davis
