// edflow-vp sweep --vary: the what-if table. Runs the virtual camera once per
// combination of the --vary lists (their cartesian product), each run a
// child `edflow-vp run` (SystemC elaborates once per process), several at a
// time, and prints one row per configuration with what an architect
// compares: flow vectors, corners, drops and skips, the fullest FIFO,
// latency, and with --power the BRAM18K, DSP48 and watts, each beside its
// difference from the first configuration (the baseline).
//   edflow-vp sweep --vary edflow.fifo.abmof_input=70,35
//       --vary match.npc[0]=3,2 --power --input REC
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/child_runs.h"
#include "apps/sweep/vary_table.h"
#include "common/output_file.h"
#include "common/output_guard.h"
#include "platforms/davis346zynq/pe_roles.h"
#include "platforms/davis346zynq/run_platform.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using Options = edflow::sweep::VaryOptions;

struct Axis {
  std::string name;
  std::vector<std::string> values;
};

// NAME=V1,V2,... ; a whole array parameter takes whole arrays separated by
// ';' (NAME=3,1,1;2,1,1), one element of it the plain list (NAME[1]=1,2).
Axis parse_axis(const std::string& text, const json& params) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw std::invalid_argument("--vary '" + text + "': expected NAME=V1,V2,...");
  Axis a{text.substr(0, eq), {}};
  if (!edflow::ParamTree::names_parameter(params, a.name))
    throw std::invalid_argument("--vary '" + text + "': no parameter '" + a.name +
                                "' (edflow-vp params lists them)");
  const bool array = params.contains(a.name) && params[a.name]["value"].is_array();
  std::stringstream ss(text.substr(eq + 1));
  for (std::string v; std::getline(ss, v, array ? ';' : ',');) {
    if (v.empty()) throw std::invalid_argument("--vary '" + text + "': an empty value");
    a.values.push_back(v);
  }
  return a;
}

// Every combination, the first axis varying slowest; the first is the baseline.
std::vector<std::vector<std::string>> combinations(const std::vector<Axis>& axes) {
  std::vector<std::vector<std::string>> out{{}};
  for (const Axis& a : axes) {
    std::vector<std::vector<std::string>> next;
    for (const auto& c : out)
      for (const auto& v : a.values) {
        next.push_back(c);
        next.back().push_back(a.name + "=" + v);
      }
    out = std::move(next);
  }
  return out;
}

struct Job {
  std::vector<std::string> sets;
  fs::path report, log;
  pid_t pid = -1;
  int exit_code = -1;
  json row;
};

// "name=value name=value": the configuration's row label.
std::string label_of(const Job& j) {
  std::string label;
  for (const auto& s : j.sets) label += (label.empty() ? "" : " ") + s;
  return label;
}

// A CSV field: quoted, inner quotes doubled (RFC 4180).
std::string csv_field(const std::string& v) {
  std::string out = "\"";
  for (char c : v) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}



double stat_value(const json& report, const std::string& group, const std::string& name) {
  const auto& s = report["stats"];
  if (!s.contains(group) || !s[group].contains(name)) return 0;
  return s[group][name].value("value", 0.0);
}

// The figures of one run that a what-if compares.
json summarise(const json& r) {
  json row;
  row["status"] = r["run"]["status"];
  row["events_in"] = r["run"]["events_in"];
  row["flow_vectors"] = stat_value(r, edflow::davis::pe_role::flow_output(), "valid_vectors");
  row["corners"] = r["output"]["registers"].contains("sfast") ? r["output"]["registers"]["sfast"].value("corners", 0) : 0;
  uint64_t drops = 0, skips = 0;
  for (const auto& d : r["drops"]) {
    const uint64_t n = d.value("count", uint64_t{0});
    (d.value("reason", std::string()).find("skipped") != std::string::npos ? skips : drops) += n;
  }
  row["dropped"] = drops;
  row["flow_skipped"] = skips;
  // The FIFO that held its writer back longest: where a smaller depth or a
  // slower PE costs throughput first (short column streams are full by
  // design, so the fill level alone does not say it).
  std::string blocking;
  double blocked_ps = 0;
  for (const auto& [name, f] : r["fifos"].items()) {
    const double t = f.value("writer_blocked_time", 0.0);
    if (t > blocked_ps) blocked_ps = t, blocking = name;
  }
  row["most_blocking_fifo"] = blocking;
  row["writer_blocked_us"] = blocked_ps / 1e6;
  row["latency_p99_us"] = r["output"]["host"]["latency_us"]["p99"];
  if (r.contains("power")) {
    const auto& total = r["power"]["resources_total"];  // the modelled IPs
    row["bram18k"] = total["bram18k"];
    row["dsp48"] = total["dsp"];
    const auto& p = r["power"]["power"];
    row["edflow_dynamic_w"] = p["edflow_dynamic_w"];
    row["total_w"] = p.value("total_dynamic_w", 0.0) + p.value("static_w", 0.0);
  }
  return row;
}

std::string cell(const json& row, const json& base, const std::string& key, const char* fmt_num) {
  if (!row.contains(key) || !row[key].is_number()) return "-";
  const double v = row[key].get<double>();
  std::string s = fmt::format(fmt::runtime(fmt_num), v);
  if (&row != &base && base.contains(key) && base[key].is_number()) {
    const double d = v - base[key].get<double>();
    if (d != 0) s += fmt::format(" ({:+.4g})", d);
  }
  return s;
}

void print_table(const std::vector<Job>& jobs, bool power) {
  const json& base = jobs.front().row;
  std::vector<std::string> head = {"configuration", "status", "flow vectors", "corners", "dropped",
                                   "flow skipped", "most blocking FIFO (writer blocked us)", "p99 latency us"};
  if (power) head.insert(head.end(), {"BRAM18K", "DSP48", "EDFLOW dyn W", "total W"});
  std::vector<std::vector<std::string>> rows;
  for (const Job& j : jobs) {
    const json& r = j.row;
    const std::string label = label_of(j);
    std::vector<std::string> c = {label.empty() ? "(defaults)" : label, r.value("status", "?")};
    if (r.contains("flow_vectors")) {
      c.insert(c.end(), {cell(r, base, "flow_vectors", "{:.0f}"), cell(r, base, "corners", "{:.0f}"),
                         cell(r, base, "dropped", "{:.0f}"), cell(r, base, "flow_skipped", "{:.0f}"),
                         r.value("most_blocking_fifo", "").empty()
                             ? std::string("none")
                             : r.value("most_blocking_fifo", "") + " " + cell(r, base, "writer_blocked_us", "{:.1f}"),
                         cell(r, base, "latency_p99_us", "{:.2f}")});
      if (power)
        c.insert(c.end(), {cell(r, base, "bram18k", "{:.0f}"), cell(r, base, "dsp48", "{:.0f}"),
                           cell(r, base, "edflow_dynamic_w", "{:.3f}"), cell(r, base, "total_w", "{:.3f}")});
    } else {
      c.resize(head.size(), "-");  // the error follows the table
    }
    rows.push_back(std::move(c));
  }
  std::vector<size_t> width(head.size(), 0);
  for (size_t i = 0; i < head.size(); ++i) width[i] = head[i].size();
  for (const auto& r : rows)
    for (size_t i = 0; i < r.size() && i < width.size(); ++i) width[i] = std::max(width[i], r[i].size());
  auto line = [&](const std::vector<std::string>& c) {
    for (size_t i = 0; i < c.size(); ++i)
      std::cout << (i ? "  " : "") << c[i] << std::string(i < width.size() ? width[i] - std::min(width[i], c[i].size()) : 0, ' ');
    std::cout << "\n";
  };
  line(head);
  for (const auto& r : rows) line(r);
  for (size_t i = 0; i < jobs.size(); ++i)
    if (jobs[i].row.contains("error")) std::cout << rows[i][0] << ": " << jobs[i].row["error"].get<std::string>() << "\n";
}

void write_csv(const std::string& path, const std::vector<Job>& jobs) {
  std::ostringstream out;
  std::vector<std::string> keys;
  for (const Job& j : jobs)
    for (const auto& [k, v] : j.row.items())
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  out << "configuration";
  for (const auto& k : keys) out << "," << k;
  out << "\n";
  for (const Job& j : jobs) {
    out << csv_field(label_of(j));
    for (const auto& k : keys) {
      out << ",";
      if (!j.row.contains(k)) continue;
      const json& v = j.row[k];
      if (v.is_string()) out << csv_field(v.get<std::string>());
      else out << v.dump();
    }
    out << "\n";
  }
  edflow::output::write_file(path, out.str());
}

int vary_grid(const Options& o) {
  if (o.vary.empty()) throw std::invalid_argument("give at least one --vary NAME=V1,V2,...");
  if (std::find(o.run_args.begin(), o.run_args.end(), "--input") == o.run_args.end() &&
      std::find(o.run_args.begin(), o.run_args.end(), "--generate") == o.run_args.end())
    throw std::invalid_argument("give --input FILE or --generate PATTERN for the runs");
  const json params = edflow::davis::platform_parameters();
  std::vector<Axis> axes;
  for (const auto& v : o.vary) axes.push_back(parse_axis(v, params));
  const auto combos = combinations(axes);
  // The tables are written after every run: a bad path is found first.
  edflow::output::PathCheck paths;
  for (size_t i = 0; i + 1 < o.run_args.size(); i += 2)
    if (o.run_args[i] == "--input" || o.run_args[i] == "--config") paths.input(o.run_args[i + 1], o.run_args[i]);
  paths.output(o.csv, "--csv").output(o.json_out, "--json").output_folder(o.keep, "--keep-reports").check();

  const fs::path dir = o.keep.empty() ? fs::temp_directory_path() / ("edflow_sweep_" + std::to_string(::getpid()))
                                      : fs::path(o.keep);
  fs::create_directories(dir);
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  std::vector<Job> jobs;
  for (size_t i = 0; i < combos.size(); ++i) {
    Job j;
    j.sets = combos[i];
    j.report = dir / fmt::format("config{}.json", i);
    j.log = dir / fmt::format("config{}.log", i);
    jobs.push_back(std::move(j));
  }

  const long cores = ::sysconf(_SC_NPROCESSORS_ONLN);
  const size_t parallel = static_cast<size_t>(o.jobs > 0 ? o.jobs : std::max(1L, cores));
  size_t next = 0, running = 0, done = 0;
  std::map<pid_t, size_t> by_pid;
  while (done < jobs.size()) {
    while (running < parallel && next < jobs.size()) {
      Job& j = jobs[next];
      std::vector<std::string> args = {self, "run", "--quiet", "--report", j.report.string()};
      if (o.power) args.push_back("--power");
      args.insert(args.end(), o.run_args.begin(), o.run_args.end());
      for (const auto& s : j.sets) args.insert(args.end(), {"--set", s});
      j.pid = edflow::app::spawn_self(args, j.log);
      by_pid[j.pid] = next++;
      ++running;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    }
    auto it = by_pid.find(pid);
    if (it == by_pid.end()) continue;
    Job& j = jobs[it->second];
    by_pid.erase(it);
    --running;
    ++done;
    j.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::ifstream in(j.report);
    json report = in ? json::parse(in, nullptr, false) : json();
    if (!report.is_discarded() && report.is_object() && report.contains("run")) {
      j.row = summarise(report);
      if (j.exit_code != 0) j.row["error"] = edflow::app::last_line(j.log);
    } else {
      j.row = {{"status", "failed"}, {"error", edflow::app::last_line(j.log)}};
    }
    if (!o.quiet) {
      std::cerr << fmt::format("[{}/{}] {}: {}\n", done, jobs.size(), label_of(j), j.row.value("status", "?"));
    }
  }
  print_table(jobs, o.power);
  if (!o.csv.empty()) write_csv(o.csv, jobs);
  if (!o.json_out.empty()) {
    json out = json::array();
    for (const Job& j : jobs) out.push_back({{"set", j.sets}, {"exit_code", j.exit_code}, {"figures", j.row}, {"report", j.report.string()}});
    edflow::output::write_file(o.json_out, out.dump(2, ' ', false, json::error_handler_t::replace) + "\n");
  }
  if (o.keep.empty()) fs::remove_all(dir);
  const bool all_ok = std::all_of(jobs.begin(), jobs.end(), [](const Job& j) { return j.exit_code == 0; });
  return all_ok ? 0 : 1;
}

}  // namespace

namespace edflow::sweep {
int vary_sweep(const VaryOptions& o) { return vary_grid(o); }
}  // namespace edflow::sweep
