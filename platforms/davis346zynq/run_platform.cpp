#include "platforms/davis346zynq/run_platform.h"

#include "common/finding_registry.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>

#include "common/output_file.h"
#include "io/input_spool.h"
#include "platforms/davis346zynq/camera_params.h"
#include "platforms/davis346zynq/davis346zynq.h"
#include "platforms/davis346zynq/ps/ps_attach.h"
#include "platforms/davis346zynq/sensor/stream_generator.h"
#include "reference/golden_row.h"
#include "reference/slice_geometry.h"
#include "platforms/davis346zynq/pl/vga_output.h"
#include "platforms/davis346zynq/work_recording.h"
#include "sim/interrupt.h"
#include "sim/progress.h"
#include "sim/run.h"
#include "sim/stats.h"
#include "sim/trace_session.h"

namespace edflow::davis {

static ParamSources sources(const RunRequest& req) {
  return {req.variant, req.config_file, req.sensor, req.assignments};
}

nlohmann::json platform_parameters() { return parameter_tree_json(); }

nlohmann::json parameter_tree_json(const ParamSources& src) {
  PlatformConfig cfg;
  ParamTree tree;
  configure(cfg, tree, src);
  return tree.effective();
}

std::string parameter_tree_toml(const ParamSources& src) {
  PlatformConfig cfg;
  ParamTree tree;
  configure(cfg, tree, src);
  return tree.to_toml();
}

// A recording from a larger sensor than the IPs are built for: the events
// beyond the slice memories are lost inside the IPs (their out-of-range
// findings say where), which is worth one clear sentence at the top.
static std::optional<Finding> sensor_mismatch(const io::StreamInfo& info, const PlatformConfig& cfg) {
  const auto& a = cfg.edflow.abmof;
  if (!cfg.edflow_enabled || info.width == 0 || info.height == 0) return std::nullopt;
  if (info.width <= a.sensor_width && info.height <= a.sensor_height) return std::nullopt;
  Finding f;
  f.code = finding_info("platform.sensor_larger_than_ip").code;
  f.place = "top.edflow";
  f.message = finding_message("platform.sensor_larger_than_ip", fmt::arg("width", info.width),
                              fmt::arg("height", info.height), fmt::arg("ip_width", a.sensor_width.get()),
                              fmt::arg("ip_height", a.sensor_height.get()));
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
  ParamTree tree;
  configure(cfg, tree, sources(req));

  if (req.play_mode != "live" && req.play_mode != "sd")
    throw std::invalid_argument("--play-mode: '" + req.play_mode + "' is not live or sd");
  const bool sd_holds_input = req.play_mode == "sd" && req.sd_files.empty();
  if (sd_holds_input && req.input.empty())
    throw std::invalid_argument("--play-mode sd: the SD card needs a recording: --input FILE or --sd-file FILE");
  // A named pipe is read once, into a copy that is opened as often as needed.
  std::optional<io::InputSpool> spool;
  if (!req.input.empty()) spool.emplace(req.input);
  const std::string input = spool ? spool->path() : req.input;
  std::vector<std::string> sd_files = sd_holds_input ? std::vector<std::string>{input} : req.sd_files;
  std::unique_ptr<io::EventReader> source;
  if (!req.generate.empty()) source = std::make_unique<StreamGenerator>(req.generate);
  else if (sd_holds_input) source = std::make_unique<NoLiveEvents>(io::open_reader(input, req.reader)->info());
  else source = io::open_reader(input, req.reader);
  auto reader = std::make_unique<io::ReplayFilter>(std::move(source), req.replay);
  std::unique_ptr<io::EventWriter> host_out;
  if (!req.host_output.empty()) {
    io::StreamInfo info = reader->info();
    host_out = io::open_writer(req.host_output, info);
  }
  // Opened before the platform is built, so that it outlives the host.
  std::optional<output::OutputFile> host_flow;  // in place with the rows, below
  if (!req.host_flow.empty()) host_flow.emplace(req.host_flow);
  sim::Progress progress(req.progress && sim::Progress::stderr_is_terminal());
  sim::install_interrupt_handler();
  sim::arm_watchdog(req.max_wall_s);

  // Counters created during elaboration bucket per window from here on.
  struct WindowsOn {
    explicit WindowsOn(const sim::WindowSpec& s) { sim::StatRegistry::instance().enable_windows(s); }
    ~WindowsOn() { sim::StatRegistry::instance().disable_windows(); }
  } windows_on(req.stat_windows);
  Davis346Zynq top("top", cfg, *reader, std::move(host_out), &progress,
                   req.dvs_full_check_by_search ? DvsStateMachine::FullCheck::Search
                                                : DvsStateMachine::FullCheck::Fast);
  PsRunOptions ps_opt;
  ps_opt.console = req.console;
  ps_opt.script = req.console_script;
  ps_opt.bridge_port = req.bridge_port;
  ps_opt.sd_files = sd_files;
  ps_opt.boot_playback = req.play_mode == "sd";
  ps_opt.reader = req.reader;
  ps_opt.replay = req.replay;
  ps_opt.usb_control = req.usb_control;
  ps_opt.firmware_elf = resolve_firmware(req.firmware);
  auto ps = attach_ps(top, cfg.ps, ps_opt);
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
  // Written whole or not at all: put in place below once the run is over.
  std::optional<output::OutputFile> rows;
  if (!req.rows_output.empty()) {
    rows.emplace(req.rows_output);
    rows->write(std::string_view(ref::kGoldenRowHeader));
    top.packer().record_rows(rows->stream());
  }
  if (host_flow) top.host().record_flow(host_flow->stream());
  std::unique_ptr<retime::WorkTraceWriter> work;
  if (!req.record_work.empty())
    work = start_work_recording(req.record_work,
                                work_trace_key(work_source_key(req.input, input, req.generate, req.replay),
                                               tree.effective(), req.variant, cfg),
                                cfg, top, ps != nullptr);
  const auto quantum = static_cast<sim::Tick>(cfg.kernel.quantum_us * sim::kPsPerUs);
  sim::TraceSession traces(req.trace);
  sim::RunOutcome outcome = sim::run_to_completion(quantum);
  traces.finish(outcome.end_time);
  progress.finish();
  // A run that failed leaves no rows or host file: they would read as
  // complete (an interrupted run's are what was processed, as its report says).
  const bool outputs_valid =
      !top.sensor().error() && !outcome.deadlock && !(ps && !ps->sd_error().empty());
  std::string output_error;  // a full disk: the report still says what ran
  if (outputs_valid) {
    try {
      top.host().close();
      if (rows) rows->commit();
      if (host_flow) host_flow->commit();
    } catch (const std::exception& e) {
      output_error = e.what();
    }
  }
  if (vga) vga->finish();

  sim::ReportInput in;
  in.command = "run";
  in.tool_version = req.tool_version;
  in.input_path = req.input;
  if (spool && spool->copied()) in.input_data_path = spool->path();
  in.input_format = io::to_string(reader->info().format);
  in.config = tree.effective();
  in.config["variant"] = req.variant;
  in.events_in = top.sensor().events_read() + (top.generator() ? top.generator()->events() : 0);
  in.interrupted = top.sensor().stopped_by_interrupt() || (ps && ps->firmware_interrupted());
  in.outcome = outcome;
  in.drops = top.drops();
  if (ps) {  // the PS's UART loses a received character when its RX FIFO is full
    const PsUart& uart = ps->subsystem().uart();
    in.drops.push_back({std::string(ps->subsystem().name()) + ".uart", "rx_fifo_full", uart.overruns(),
                        uart.first_overrun(), "byte_index"});
  }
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
  if (ps && top.edflow()) in.extra["register_writes"] = ps->register_writes().json();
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
  if (auto series = traces.series_json(); !series.is_null()) result.report["series"] = series;
  if (req.stat_windows.length) result.windows = sim::StatRegistry::instance().windowed();
  result.power = sim::StatRegistry::instance().power_declarations();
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
  } else if (ps && !ps->firmware_error().empty()) {
    result.ok = false;
    result.error = ps->firmware_error();
    result.report["run"]["status"] = "incomplete";
    result.report["run"]["error"] = result.error;
  } else if (outcome.deadlock) {
    result.ok = false;
    result.error = outcome.deadlock_message();
  }
  if (work && result.ok && !in.interrupted && output_error.empty()) {
    try {
      finish_work_recording(*work, result.report);
    } catch (const std::exception& e) {
      output_error = e.what();
    }
  }
  if (!output_error.empty() && result.ok) {
    result.ok = false;
    result.error = output_error;
    result.report["run"]["output_error"] = output_error;
  }
  // Only a recording read to its end can be short (not one a --to window or
  // an interrupt stopped early).
  if (result.ok && !in.interrupted && !rc.reached_window_end && req.generate.empty() && !sd_holds_input)
    result.short_input = io::short_input(*reader);
  return result;
}

}  // namespace edflow::davis
