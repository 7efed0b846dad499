// edflow-vp retime: the EDFLOW IP's and the back end's figures for other
// timing parameters from a work trace (run --record-work), without
// SystemC (issue 22; retime/chain_retimer.h). The run's input, window and parameters are
// given as to `run`, so that a trace of another input or function is
// refused; --set may change only the re-timed parameters.
//   edflow-vp retime --trace T --input REC [--time-scale S] --set usb.fifo_depth=64 ...
#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/command.h"
#include "common/output_file.h"
#include "common/output_guard.h"
#include "io/replay_filter.h"
#include "platforms/davis346zynq/camera_params.h"
#include "platforms/davis346zynq/platform_config.h"
#include "platforms/davis346zynq/run_platform.h"
#include "platforms/davis346zynq/work_recording.h"
#include "retime/back_end_retimer.h"
#include "retime/chain_retimer.h"

namespace {

using nlohmann::json;
namespace rt = edflow::retime;

struct Options {
  std::string trace, input, generate, variant = "as-built", config_file, json_out;
  std::vector<std::string> sets;
  edflow::io::ReplayOptions replay;
  std::string crop;
  bool quiet = false;
};

bool is_covered(const std::string& set) { return rt::is_covered(set.substr(0, set.find('='))); }

// The trace, once its key matches this run's (input, window, parameters
// other than the re-timed ones); cfg: this run's configuration.
rt::WorkTrace checked_trace(const Options& o, edflow::davis::PlatformConfig& cfg) {
  if (o.input.empty() && o.generate.empty())
    throw std::invalid_argument("give the run's --input (or --generate): a trace is re-timed only for its own input");
  rt::WorkTrace t = rt::WorkTrace::load(o.trace);
  edflow::ParamTree tree;
  edflow::davis::configure(cfg, tree, {o.variant, o.config_file, "", o.sets});
  const json key = edflow::davis::work_trace_key(
      edflow::davis::work_source_key(o.input, o.input, o.generate, o.replay), tree.effective(), o.variant, cfg);
  if (auto d = edflow::davis::work_key_difference(t.key(), key); !d.empty())
    throw std::invalid_argument("work trace " + o.trace + " does not fit this run: " + d);
  return t;
}

int retime(const Options& o) {
  edflow::output::PathCheck paths;
  paths.input(o.trace, "--trace").input(o.input, "--input").input(o.config_file, "--config");
  paths.output(o.json_out, "--json").check();
  edflow::davis::PlatformConfig cfg;
  const rt::WorkTrace t = checked_trace(o, cfg);
  std::vector<std::string> covered;
  for (const auto& s : o.sets)
    if (is_covered(s)) covered.push_back(s);
  const rt::ChainParams chain = edflow::davis::chain_params(cfg);
  const auto t0 = std::chrono::steady_clock::now();
  const rt::Retimed r = rt::retime_chain(t, chain, rt::back_end_params(t, covered));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  json out = r.report;
  if (r.changed) {
    out = {{"retime", {{"trace", o.trace}, {"events", r.events}}},
           {"changed", {{"event_index", r.changed->event_index}, {"ip_output_event", r.changed->ip_output}, {"place", r.changed->place},
                        {"reason", r.changed->reason}}}};
  }
  out["retime"]["wall_s"] = wall;
  if (!o.json_out.empty()) edflow::output::write_file(o.json_out, out.dump(2) + "\n");
  if (r.changed) {
    std::cerr << fmt::format("edflow-vp retime: event {} (the {}th to leave the IP) at {}: {}; this "
                             "configuration needs a full run\n",
                             r.changed->event_index, r.changed->ip_output + 1, r.changed->place, r.changed->reason);
    return 3;
  }
  if (!o.quiet)
    std::cout << fmt::format("re-timed {} events in {:.3f} s ({:.1f} M events/s): {:.6f} s simulated, "
                             "host p99 {} us\n",
                             r.events, wall, r.events / std::max(wall, 1e-9) / 1e6,
                             out["run"]["simulated_time_s"].get<double>(),
                             out["output"]["host"]["latency_us"]["p99"].dump());
  return 0;
}

edflow::app::CommandSetup setup = [](CLI::App& sub) -> std::function<int()> {
  auto o = std::make_shared<Options>();
  sub.add_option("--trace", o->trace, "work trace of a run (run --record-work)")->required();
  auto* input = sub.add_option("--input,-i", o->input, "the run's recording");
  auto* gen = sub.add_option("--generate", o->generate, "or the run's generated stream");
  input->excludes(gen);
  sub.add_option("--variant", o->variant, "the run's variant")->check(CLI::IsMember({"as-built", "thesis"}));
  sub.add_option("--config,-c", o->config_file, "the run's TOML file of parameters");
  sub.add_option("--set", o->sets,
                 "parameter name=value: the run's, and the re-timed ones changed (the back end's "
                 "usb.* and edflow.fifo.output; the EDFLOW IP's FIFO depths, sfast.timing.*, "
                 "abmof.timing.* cycles, match.npc, memory.ports; the front end's aer.* cycles, backlog and DVS FIFO: "
                 "retime/back_end_retimer.h kCovered)");
  sub.add_option("--time-scale", o->replay.time_scale, "the run's --time-scale");
  sub.add_option("--from", o->replay.from_us, "the run's --from");
  sub.add_option_function<int64_t>("--to", [o](int64_t v) { o->replay.to_us = v; }, "the run's --to");
  sub.add_option("--crop", o->crop, "the run's --crop");
  sub.add_option("--rate-cap", o->replay.rate_cap_eps, "the run's --rate-cap");
  sub.add_option("--json", o->json_out, "write the re-timed figures (report-shaped JSON) here");
  sub.add_flag("--quiet,-q", o->quiet, "no summary line");
  return [o] {
    if (!o->crop.empty()) o->replay.crop = edflow::io::parse_crop(o->crop);
    return retime(*o);
  };
};

const edflow::app::RegisterCommand reg{"retime", "re-time a run's EDFLOW IP and back end from its work trace", setup};

}  // namespace
