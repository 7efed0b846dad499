#include "sim/report.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>
#include <openssl/evp.h>

#include "common/output_file.h"
#include "sim/interrupt.h"
#include "sim/pe.h"
#include "sim/report_service.h"
#include "sim/stats.h"
#include "sim/timed_fifo.h"

namespace edflow::sim {

using nlohmann::json;

std::string sha256_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot open " + path + " to hash it");
  EVP_MD_CTX* ctx = EVP_MD_CTX_new();
  EVP_DigestInit_ex(ctx, EVP_sha256(), nullptr);
  std::vector<char> buf(1 << 16);
  while (f) {
    f.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    EVP_DigestUpdate(ctx, buf.data(), static_cast<size_t>(f.gcount()));
  }
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int n = 0;
  EVP_DigestFinal_ex(ctx, md, &n);
  EVP_MD_CTX_free(ctx);
  std::string hex;
  for (unsigned i = 0; i < n; ++i) hex += fmt::format("{:02x}", md[i]);
  return hex;
}

static std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

static json dist_json(const Distribution& d) {
  return {{"count", d.count()}, {"min", d.min()},  {"mean", d.mean()},          {"max", d.max()},
          {"p50", d.percentile(0.5)}, {"p95", d.percentile(0.95)}, {"p99", d.percentile(0.99)}};
}

static json pe_json(const Pe& pe, Tick span) {
  const double s = span ? static_cast<double>(span) : 1.0;
  return {{"items_in", pe.items_in()},
          {"items_out", pe.items_out()},
          {"ii_cycles", dist_json(pe.ii())},
          {"latency_cycles", dist_json(pe.latency())},
          {"busy_share", pe.busy_time() / s},
          {"starved_share", pe.starved_time() / s},
          {"backpressure_share", pe.backpressure_time() / s}};
}

static json fifo_json(const FifoBase& f) {
  json occ;
  f.stats().to_json(f.occupancy(), occ);
  json j = {{"depth", f.depth()}, {"writer", f.writer_name()}, {"reader", f.reader_name()},
            {"occupancy", occ}, {"first_full", f.first_full().to_json("write_index")}};
  for (const char* c : {"pushes", "rejected", "writer_blocked_time", "reader_starved_time"})
    if (auto* st = dynamic_cast<const Counter*>(f.stats().find(c))) j[c] = st->value();
  return j;
}

json build_report(const ReportInput& in) {
  const auto& o = in.outcome;
  json r;
  r["schema"] = "edflow-vp/report";
  r["schema_version"] = kReportSchemaVersion;
  r["tool"] = {{"name", "edflow-vp"}, {"version", in.tool_version}};
  r["command"] = in.command;
  r["created"] = utc_now();
  if (!in.input_path.empty()) {
    std::error_code ec;
    const std::string& data = in.input_data_path.empty() ? in.input_path : in.input_data_path;
    const auto bytes = std::filesystem::file_size(data, ec);
    r["input"] = {{"path", in.input_path},
                  {"format", in.input_format},
                  {"bytes", ec ? 0 : bytes},
                  {"sha256", ec ? std::string() : sha256_file(data)}};
  }
  r["config"] = in.config;
  const double sim_s = o.end_time / 1e12;
  const bool interrupted = in.interrupted || o.halted;
  std::string status = o.deadlock ? "deadlock" : (interrupted ? "interrupted" : "completed");
  r["run"] = {{"status", status},
              {"wall_time_s", o.wall_seconds},
              {"simulated_time_s", sim_s},
              {"events_in", in.events_in},
              {"events_per_wall_s", o.wall_seconds > 0 ? in.events_in / o.wall_seconds : 0.0}};
  // Why it stopped (a signal or the --max-wall-s watchdog), and whether what
  // entered was simulated to the end (drained) or stopped mid-way.
  if (interrupted) r["run"]["stop"] = {{"reason", to_string(stop_reason())}, {"drained", !o.halted}};
  if (o.deadlock) {
    json b = json::array();
    for (auto& p : o.blocked)
      b.push_back({{"process", p.process}, {"fifo", p.fifo}, {"reason", p.reason},
                   {"local_time_us", p.local_time / 1e6}});
    r["run"]["deadlock"] = {{"time_us", o.deadlock_time / 1e6}, {"blocked", b},
                            {"message", o.deadlock_message()}};
  }
  r["pes"] = json::object();
  for (auto* pe : Pe::all()) r["pes"][pe->name()] = pe_json(*pe, o.end_time);
  add_service_sections(r, o.end_time);
  r["fifos"] = json::object();
  for (auto* f : FifoBase::all()) r["fifos"][f->path()] = fifo_json(*f);
  r["drops"] = json::array();
  for (auto& d : in.drops)
    r["drops"].push_back({{"place", d.place}, {"reason", d.reason}, {"count", d.count},
                          {"first", d.first.to_json(d.index_name)}});
  r["findings"] = json::array();
  for (auto& f : in.findings)
    r["findings"].push_back({{"code", f.code}, {"place", f.place}, {"message", f.message},
                             {"t_us", f.t_us}, {"event_index", f.event_index},
                             {"occurrences", f.occurrences}});
  if (!in.extra.is_null()) r["output"] = in.extra;
  r["stats"] = StatRegistry::instance().to_json();
  return r;
}

std::string dump_json(const json& j, int indent) {
  // A file name or a message quoting an input line may hold bytes that are
  // not UTF-8: they become U+FFFD rather than an exception that loses the
  // report and the error it carries.
  return j.dump(indent, ' ', false, json::error_handler_t::replace);
}

void write_report(const std::string& path, const json& report) {
  output::write_file(path, dump_json(report) + "\n");
}

// The few lines an architect reads first: status and rate, where events
// were lost, the busiest PEs and the fullest FIFOs (the report has all).
std::string human_summary(const json& r) {
  constexpr size_t kTop = 8;
  const auto& run = r["run"];
  std::string s = fmt::format(
      "{}: {} events in {:.3f} s simulated, {:.2f} s wall ({:.2f} M ev/s)\n",
      run["status"].get<std::string>(), run["events_in"].get<uint64_t>(),
      run["simulated_time_s"].get<double>(), run["wall_time_s"].get<double>(),
      run["events_per_wall_s"].get<double>() / 1e6);
  if (run.contains("deadlock")) s += "  " + run["deadlock"]["message"].get<std::string>() + "\n";
  for (auto& d : r["drops"])
    if (d["count"].get<uint64_t>())
      s += fmt::format("  lost {} at {} ({})\n", d["count"].get<uint64_t>(),
                       d["place"].get<std::string>(), d["reason"].get<std::string>());
  std::vector<std::pair<double, std::string>> pes;
  for (auto& [name, pe] : r["pes"].items()) pes.emplace_back(pe["busy_share"].get<double>(), name);
  std::sort(pes.rbegin(), pes.rend());
  // II: the achieved interval between items; service: what the PE itself
  // needs per item (report_service.h).
  s += fmt::format("  {:<44} {:>10} {:>8} {:>8} {:>8} {:>7} {:>7} {:>7}\n", "busiest PEs", "items",
                   "II mean", "II min", "service", "busy", "starved", "backpr.");
  for (size_t i = 0; i < pes.size() && i < kTop; ++i) {
    const auto& pe = r["pes"][pes[i].second];
    s += fmt::format("  {:<44} {:>10} {:>8.1f} {:>8.0f} {:>8.1f} {:>6.1f}% {:>6.1f}% {:>6.1f}%\n",
                     pes[i].second, pe["items_in"].get<uint64_t>(),
                     pe["ii_cycles"]["mean"].get<double>(), pe["ii_cycles"]["min"].get<double>(),
                     pe.contains("service_cycles") ? pe["service_cycles"]["mean"].get<double>() : 0.0,
                     100 * pe["busy_share"].get<double>(),
                     100 * pe["starved_share"].get<double>(),
                     100 * pe["backpressure_share"].get<double>());
  }
  s += bottleneck_line(r);
  std::vector<std::pair<double, std::string>> fifos;
  for (auto& [name, f] : r["fifos"].items())
    fifos.emplace_back(f["occupancy"]["max"].get<double>() / f["depth"].get<double>(), name);
  std::sort(fifos.rbegin(), fifos.rend());
  s += fmt::format("  {:<44} {:>10} {:>8} {:>8} {:>7}\n", "fullest FIFOs", "depth", "max", "mean",
                   "full");
  for (size_t i = 0; i < fifos.size() && i < kTop; ++i) {
    const auto& f = r["fifos"][fifos[i].second];
    s += fmt::format("  {:<44} {:>10} {:>8} {:>8.2f} {:>6.2f}%\n", fifos[i].second,
                     f["depth"].get<size_t>(), f["occupancy"]["max"].get<size_t>(),
                     f["occupancy"]["mean"].get<double>(),
                     100 * f["occupancy"]["time_full_share"].get<double>());
  }
  s += fmt::format("  ({} PEs and {} FIFOs in all; every figure is in the JSON report)\n", pes.size(),
                   fifos.size());
  for (auto& f : r["findings"])
    s += fmt::format("  finding {}: {}\n", f["code"].get<std::string>(),
                     f["message"].get<std::string>());
  return s;
}

}  // namespace edflow::sim
