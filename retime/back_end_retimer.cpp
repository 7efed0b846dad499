#include "retime/back_end_retimer.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "retime/back_end.h"

namespace edflow::retime {

using nlohmann::json;
using sim::Tick;

namespace {

json stat_json(const sim::Stat& s) {
  json out;
  s.to_json({"", "", ""}, out);
  return out;
}

}  // namespace

json BackEnd::report(const WorkTrace& t, bool chain, Tick end_other) {
  const json& foot = t.footer();
  const Tick end = std::max(end_other, last_time());
  json r;
  r["run"] = {{"status", "completed"}, {"simulated_time_s", end / 1e12}, {"events_in", foot.at("events_in")}};
  r["fifos"] = foot.at("fifos");
  r["fifos"][kOutputFifo] = out_.report(end, chain ? out_.writer_blocked : foot.at("output_fifo_writer_blocked_ps").get<Tick>(),
                                         foot.at("output_fifo_writer").get<std::string>(), kPacker);
  r["fifos"][kUsbFifo] = usb_.report(end, usb_.writer_blocked, kPacker, kUsbLink);
  r["pes"][kPacker] = packer_.report(end);
  r["pes"][kUsbLink] = link_.report(end);
  r["drops"] = foot.at("drops");
  r["output"]["host"] = {{"events", host_events_},
                         {"latency_us", {{"p50", host_latency_.percentile(0.5)},
                                         {"p95", host_latency_.percentile(0.95)},
                                         {"p99", host_latency_.percentile(0.99)},
                                         {"max", host_latency_.max()}}}};
  json& st = r["stats"];
  st[kPacker] = {{"words", words_}, {"dropped_words", 0}, {"throttled_time", throttled_},
                 {"flow_latency", stat_json(flow_latency_)}};
  st[kUsbLink] = {{"packets", packets_}, {"bytes", bytes_}, {"oversize_packets", oversize_},
                  {"packet_bytes", stat_json(packet_bytes_)}};
  st[kHost] = {{"events", host_events_}, {"results", host_results_}, {"packets", host_packets_},
               {"latency", stat_json(host_latency_)}};
  return r;
}

namespace {

int covered_int(const std::string& name, const std::string& v) {
  size_t used = 0;
  const long x = std::stol(v, &used);
  if (used != v.size()) throw std::invalid_argument(name + "=" + v + ": not an integer");
  return static_cast<int>(x);
}

}  // namespace

BackEndParams back_end_params(const WorkTrace& t, const std::vector<std::string>& sets) {
  const json& rec = t.key().at("recorded");
  json values = json::object();
  for (const auto& n : kBackEndCovered) values[n] = rec.at(n).at("value");
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    const std::string name = s.substr(0, eq);
    if (eq == std::string::npos) throw std::invalid_argument("--set " + s + ": give name=value");
    if (!is_covered(name)) {
      std::string list;
      for (const auto& n : kCovered) list += (list.empty() ? "" : ", ") + n;
      throw std::invalid_argument(name + " is not re-timed (the re-timer covers the front end, the EDFLOW IP "
                                  "and the back end: " + list + "); run the platform for it");
    }
    if (std::find(kBackEndCovered.begin(), kBackEndCovered.end(), name) == kBackEndCovered.end()) continue;
    const std::string v = s.substr(eq + 1);
    try {
      values[name] = name == "usb.bandwidth_mbyte_s" || name == "clock_mhz" ? json(std::stod(v)) : json(covered_int(name, v));
    } catch (const std::logic_error&) {
      throw std::invalid_argument("--set " + s + ": not a number");
    }
    const auto& range = rec.at(name).at("range");
    if (values[name].get<double>() < range[0].get<double>() || values[name].get<double>() > range[1].get<double>())
      throw std::invalid_argument(fmt::format("{} = {} is outside [{}, {}]", name, v, range[0].dump(), range[1].dump()));
  }
  BackEndParams p;
  p.usb_fifo_depth = values["usb.fifo_depth"].get<int>();
  p.usb_throttle_level = values["usb.throttle_level"].get<int>();
  p.usb_bandwidth_mbyte_s = values["usb.bandwidth_mbyte_s"].get<double>();
  p.usb_max_packet_bytes = values["usb.max_packet_bytes"].get<int>();
  p.usb_packet_overhead_bytes = values["usb.packet_overhead_bytes"].get<int>();
  p.output_fifo_depth = values["edflow.fifo.output"].get<int>();
  p.clock_mhz = values["clock_mhz"].get<double>();
  // The platform's own rules (PlatformConfig::validate).
  if (p.usb_throttle_level >= p.usb_fifo_depth)
    throw std::invalid_argument("usb.throttle_level must be below usb.fifo_depth, or the controller never pauses");
  if (p.usb_max_packet_bytes % 2) throw std::invalid_argument("usb.max_packet_bytes must be even: the FIFO holds 16-bit words");
  return p;
}

Retimed retime_back_end(const WorkTrace& t, const BackEndParams& p) {
  if (t.key().value("with_ps", false))
    throw std::invalid_argument("work trace " + t.path() + ": recorded with the PS running; the re-timer covers plain runs");
  BackEnd b(t, p);
  Retimed out;
  uint64_t i = 0;
  bool ok = true;
  t.for_each([&](const WorkItem& it) {
    if (ok) ok = b.event(i++, it);
  });
  out.events = i;
  if (!ok) {
    out.changed = b.changed();
    return out;
  }
  b.finish();
  out.report = b.report(t, false, t.footer().at("end_time_other_ps").get<Tick>());
  out.report["retime"] = {{"trace", t.path()}, {"covered", kCovered}, {"events", i}};
  return out;
}

}  // namespace edflow::retime
