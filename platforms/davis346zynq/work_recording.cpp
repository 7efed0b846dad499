#include "platforms/davis346zynq/work_recording.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "io/replay_filter.h"
#include "platforms/davis346zynq/davis346zynq.h"
#include "retime/back_end_retimer.h"
#include "sim/report.h"
#include "sim/timed_fifo.h"

namespace edflow::davis {

using nlohmann::json;

namespace {

bool covered(const std::string& name) { return retime::is_covered(name); }

// FNV-1a, 64 bits: a name for the function-relevant parameters, not a
// protection (the key holds the values themselves).
std::string fnv1a(const std::string& s) {
  uint64_t h = 14695981039346656037ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return fmt::format("{:016x}", h);
}

}  // namespace

json work_source_key(const std::string& input, const std::string& data_path, const std::string& generate,
                     const io::ReplayOptions& r) {
  json src;
  if (!generate.empty()) {
    src["generate"] = generate;
  } else {
    std::error_code ec;
    src["input"] = {{"bytes", std::filesystem::file_size(data_path, ec)}, {"sha256", sim::sha256_file(data_path)}};
    (void)input;  // the path may differ (a copy, another folder): the content decides
  }
  src["replay"] = {{"time_scale", r.time_scale},
                   {"from_us", r.from_us},
                   {"to_us", r.to_us ? json(*r.to_us) : json(nullptr)},
                   {"crop", r.crop ? json({r.crop->x, r.crop->y, r.crop->width, r.crop->height}) : json(nullptr)},
                   {"width", r.width ? json(*r.width) : json(nullptr)},
                   {"height", r.height ? json(*r.height) : json(nullptr)},
                   {"scale_coordinates", r.scale_coordinates},
                   {"rate_cap_eps", r.rate_cap_eps},
                   {"rate_cap_mode", static_cast<int>(r.rate_cap_mode)},
                   {"burst_events", r.burst_events}};
  return src;
}

json work_trace_key(const json& source, const json& effective, const std::string& variant,
                    const PlatformConfig& cfg) {
  json config = json::object(), recorded = json::object();
  for (const auto& [name, p] : effective.items()) {
    if (!p.is_object() || !p.contains("value")) continue;
    if (covered(name)) recorded[name] = {{"value", p["value"]}, {"range", p["range"]}};
    else config[name] = p["value"];
  }
  const sim::Tick pl_period = sim::ClockDomain(cfg.kernel.clock_mhz.get()).period();
  const sim::Tick usb_period = sim::ClockDomain(kUlpiMhz).period();
  const bool with_result = cfg.edflow_enabled;
  json key = {{"cut", "the EDFLOW IP from its input FIFO on and the back end (retime/chain_retimer.h)"},
              {"source", source},
              {"variant", variant},
              {"config", config},
              {"recorded", recorded},
              {"clock_period_ps", pl_period},
              {"usb_period_ps", usb_period},
              {"with_result", with_result}};
  key["time_quantum_ps"] = key["clock_period_ps"];
  key["function_hash"] = fnv1a(json{{"source", source}, {"variant", variant}, {"config", config}}.dump());
  return key;
}

std::unique_ptr<retime::WorkTraceWriter> start_work_recording(const std::string& path, const json& key,
                                                              const PlatformConfig& cfg, Davis346Zynq& top,
                                                              bool with_ps) {
  const auto refuse = [](const std::string& why) {
    return std::invalid_argument("--record-work: " + why + "; the re-timer replays plain runs");
  };
  if (with_ps) throw refuse("the PS runs (firmware, console, bridge, SD playback or USB control)");
  if (!top.edflow()) throw refuse("EDFLOW is off (edflow_enabled false)");
  if (cfg.usb.drop_when_full) throw refuse("usb.drop_when_full drops words (the function would follow the timing)");
  // Injected stalls are timing the trace does not hold: a re-timing would
  // leave them out and report other figures as if they were the run's.
  if (!cfg.stall.pes.get().empty()) throw refuse("stall.pes injects stalls (the re-timers do not replay them)");
  // What the chain re-timer does not cover (retime/chain_retimer.h).
  const auto& e = cfg.edflow;
  if (e.efast()) throw refuse("edflow.corner_detector is efast (the chain re-timer knows SFAST's PEs)");
  if (e.memory.slice_clear == pe::SliceClearMode::Background)
    throw refuse("abmof.slice_clear is background (RWSlices' timing then follows its rotation times)");
  if (top.edflow()->sfast_registers().config.last() & 3u)
    throw refuse("SFAST's config sets fake-corner or filter mode (bits 0, 1; not in the trace)");
  const pe::TokenFifo& out = top.edflow()->output();
  auto w = std::make_unique<retime::WorkTraceWriter>(path, key, out.depth(), out.free_latency(),
                                                     key.at("time_quantum_ps").get<sim::Tick>());
  top.packer().record_work(w.get());
  top.sensor().record_work(w.get());
  top.davis_controller().dvs_state_machine().record_work(w.get());
  return w;
}

void finish_work_recording(retime::WorkTraceWriter& w, const json& report) {
  sim::Tick end_other = 0, out_blocked = 0;
  std::string out_writer;
  for (const sim::FifoBase* f : sim::FifoBase::all()) {
    if (f->path() == retime::kUsbFifo) continue;
    if (f->path() == retime::kOutputFifo) {
      if (auto* c = dynamic_cast<const sim::Counter*>(f->stats().find("writer_blocked_time"))) out_blocked = c->value();
      out_writer = f->writer_name();
      continue;
    }
    end_other = std::max(end_other, f->last_activity());
  }
  json fifos = json::object();
  for (const auto& [name, f] : report.at("fifos").items()) fifos[name] = f;
  // Every event the IP took must have left it: the trace has no record of
  // one that stayed inside (a filter would have been refused at the start).
  const auto& in = report.at("fifos").at("top.edflow.ip_input");
  if (in.at("pushes").get<uint64_t>() != w.events())
    throw std::runtime_error(fmt::format("--record-work: {} events entered the EDFLOW IP but {} left it; the trace "
                                         "cannot be re-timed", in.at("pushes").get<uint64_t>(), w.events()));
  w.finish({{"end_time_other_ps", end_other},
            {"events_in", report.at("run").at("events_in")},
            {"fifos", fifos},
            {"drops", report.at("drops")},
            {"output_fifo_writer_blocked_ps", out_blocked},
            {"output_fifo_writer", out_writer}});
}

retime::ChainParams chain_params(const PlatformConfig& cfg) {
  const auto& e = cfg.edflow;
  retime::ChainParams p;
  p.sfast = e.sfast_timing;
  p.abmof = e.abmof_timing;
  p.fifo = e.fifo;
  p.npc = e.abmof.match.npc.get();
  p.block = e.abmof.match.block.get();
  p.scales = e.abmof.scales;
  p.ports = pe::cost::slice_ports_per_kind(e.memory.ports);
  p.reorder = e.abmof_timing.reorder;
  p.aer = cfg.aer;
  return p;
}

std::string work_key_difference(const json& trace, const json& run) {
  if (trace.value("source", json()) != run.value("source", json())) {
    const json &a = trace["source"], &b = run["source"];
    for (const auto& [k, v] : b.items())
      if (!a.contains(k) || a[k] != v)
        return fmt::format("the trace was recorded for another {} ({} there, {} here)", k,
                           a.contains(k) ? a[k].dump() : "none", v.dump());
    return "the trace was recorded for another input";
  }
  if (trace.value("variant", "") != run.value("variant", "")) return "the trace was recorded for another variant";
  const json &a = trace["config"], &b = run["config"];
  for (const auto& [k, v] : b.items())
    if (!a.contains(k) || a[k] != v)
      return fmt::format("{} is {} here but {} in the trace: not a parameter the re-timer covers", k, v.dump(),
                         a.contains(k) ? a[k].dump() : "absent");
  for (const auto& [k, v] : a.items())
    if (!b.contains(k)) return k + " is in the trace's parameters but not in this run's";
  return "";
}

}  // namespace edflow::davis
