// The platform benchmark of issue 8, one command:
//   build/bench/bench_platform [--json out.json] [--quick] [--work DIR]
//                              [--long-events N] [--only NAME]
// Writes its inputs once into DIR (default build/bench/platform-data), runs
// every platform configuration as a child `edflow-vp run` (SystemC allows
// one elaboration per process) and measures the child's user + system CPU
// time and peak RSS with wait4(), so a busy shared machine changes the
// figures less than wall time would. Prints a table, writes JSON.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bench/platform/bench_inputs.h"
#include "bench/platform/bench_kernels.h"
#include "reference/slice_geometry.h"

namespace {

using nlohmann::json;
using namespace edflow::bench;
namespace fs = std::filesystem;

struct Child {
  bool ok = false;
  double cpu_s = 0;       // user + system
  double rss_mb = 0;      // peak resident set
  json report;            // the run's JSON report (empty for golden)
};

// Runs argv as a child with stdout/stderr to a log; the CPU time and peak
// RSS come from the kernel's accounting of that child alone.
Child run_child(const std::vector<std::string>& args, const std::string& log) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    if (std::FILE* f = std::fopen(log.c_str(), "w")) {
      dup2(fileno(f), 1);
      dup2(fileno(f), 2);
    }
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  rusage ru{};
  wait4(pid, &status, 0, &ru);
  Child c;
  c.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  c.cpu_s = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
            1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  c.rss_mb = static_cast<double>(ru.ru_maxrss) / 1024.0;  // Linux: kB
  if (!c.ok) std::cerr << "bench_platform: failed (see " << log << "): " << args[0] << " " << args[1] << "\n";
  return c;
}

struct Bench {
  std::string vp = EDFLOW_VP_PATH;
  std::string work;
  json out = json::object();
  int seq = 0;

  // One timed platform run; rows: also write the per-event rows there.
  Child platform(const std::string& input, const std::vector<std::string>& sets,
                 const std::string& rows = "") {
    const std::string report = fmt::format("{}/run{}.json", work, seq++);
    std::vector<std::string> a = {vp, "run", "--input", input, "--quiet", "--report", report};
    for (const auto& s : sets) a.insert(a.end(), {"--set", s});
    if (!rows.empty()) a.insert(a.end(), {"--rows", rows});
    Child c = run_child(a, report + ".log");
    if (c.ok) c.report = json::parse(std::ifstream(report));
    return c;
  }
  Child golden(const std::string& input, const std::string& rows) {
    return run_child({vp, "golden", "--input", input, "--out", rows}, fmt::format("{}/golden{}.log", work, seq++));
  }
};

uint64_t events_in(const Child& c) { return c.ok ? c.report["run"]["events_in"].get<uint64_t>() : 0; }

bool same_file(const std::string& a, const std::string& b) {
  std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
  std::istreambuf_iterator<char> ea, eb;
  return fa && fb && std::equal(std::istreambuf_iterator<char>(fa), ea, std::istreambuf_iterator<char>(fb), eb);
}

// Everything a run reports except what depends on the host (wall time,
// kernel activations, tool paths): the statistics decoupling must not change.
json simulated_part(json r) {
  for (const char* k : {"run", "config", "tool", "input", "created", "command"}) r.erase(k);
  return r;
}

json throughput(const Child& c, const std::string& what) {
  const double ev = static_cast<double>(events_in(c));
  return {{"ok", c.ok}, {"events", ev}, {"cpu_s", c.cpu_s}, {"rss_mb", c.rss_mb},
          {"events_per_s", c.cpu_s > 0 ? ev / c.cpu_s : 0}, {"what", what}};
}

}  // namespace

int main(int argc, char** argv) {
  Bench b;
  std::string json_out, only;
  bool quick = false;
  uint64_t long_events = 50'000'000;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--json") json_out = next();
    else if (a == "--quick") quick = true;
    else if (a == "--work") b.work = next();
    else if (a == "--long-events") long_events = std::stoull(next());
    else if (a == "--only") only = next();
    else if (a == "--edflow-vp") b.vp = next();
    else {
      std::cerr << "usage: bench_platform [--json out.json] [--quick] [--work DIR] [--long-events N] "
                   "[--only real|synth|dense|ratios|sensor|rss|kernels] [--edflow-vp PATH]\n";
      return 2;
    }
  }
  if (b.work.empty()) b.work = (fs::path(argv[0]).parent_path() / "platform-data").string();
  fs::create_directories(b.work);
  const uint64_t scale = quick ? 20 : 1;  // --quick: every size / 20
  const std::string shared = EDFLOW_SHARED_DIR;
  const std::string demo = shared + "/data/davis346-emlb-demo01.aedat4";
  const std::string sample = shared + "/data/davis346-sample.aedat4";
  auto want = [&](const char* n) { return only.empty() || only == n; };
  json& o = b.out;
  o["schema_version"] = 1;
  o["quick"] = quick;

  if (want("real")) {
    const std::string d = repeated_recording(demo, b.work, 3'000'000 / scale);
    const std::string s = repeated_recording(sample, b.work, 1'000'000 / scale);
    o["real"]["demo01"] = throughput(b.platform(d, {}), "demo01 repeated, default platform");
    o["real"]["sample"] = throughput(b.platform(s, {}), "sample repeated, default platform");
  }
  if (want("synth") || want("dense")) {
    for (double meps : {1.0, 5.0, 20.0}) {
      const std::string f = synthetic_stream({meps * 1e6, 346, 260, 2'000'000 / scale}, b.work);
      const std::string key = fmt::format("{:g}Meps", meps);
      if (want("synth")) o["synth"][key] = throughput(b.platform(f, {}), key + " synthetic, default");
      if (want("dense")) {
        Child c = b.platform(f, {"match.dense=true"});
        json t = throughput(c, key + " synthetic, dense ABMOF");
        // Events that ran the block match: scale-0 SADs / (b^2 (2r+1)^2).
        const double matched =
            c.ok ? c.report["stats"]["top.edflow.abmof.s0.col_sad"]["sad_ops"]["value"].get<double>() / (25.0 * 25 * 49) : 0;
        t["flow_vectors"] = matched;
        t["flow_vectors_per_s"] = c.cpu_s > 0 ? matched / c.cpu_s : 0;
        o["dense"][key] = t;
      }
    }
  }
  if (want("ratios")) {
    // Timed vs untimed on the same input, both writing the per-event rows.
    const std::string d = repeated_recording(demo, b.work, 1'000'000 / scale);
    const std::string rt = b.work + "/rows_timed.csv", ru = b.work + "/rows_untimed.csv";
    Child t = b.platform(d, {}, rt);
    Child u = b.golden(d, ru);
    o["ratios"]["timed_vs_untimed"] = {{"timed_cpu_s", t.cpu_s}, {"untimed_cpu_s", u.cpu_s},
                                       {"ratio", u.cpu_s > 0 ? t.cpu_s / u.cpu_s : 0},
                                       {"identical_rows", t.ok && u.ok && same_file(rt, ru)},
                                       {"events", events_in(t)}};
    // Decoupling on (default quantum) vs off (quantum 0).
    const std::string d1 = repeated_recording(demo, b.work, 300'000 / scale);
    Child on = b.platform(d1, {});
    Child off = b.platform(d1, {"quantum_us=0"});
    o["ratios"]["decoupling"] = {{"on_cpu_s", on.cpu_s}, {"off_cpu_s", off.cpu_s},
                                 {"speedup", on.cpu_s > 0 ? off.cpu_s / on.cpu_s : 0},
                                 {"identical_statistics", on.ok && off.ok && simulated_part(on.report) == simulated_part(off.report)},
                                 {"events", events_in(on)}};
  }
  if (want("sensor")) {
    json& s = o["sensor"];
    double base = 0;
    for (auto [w, h] : {std::pair<uint16_t, uint16_t>{346, 260}, {640, 480}, {1280, 720}}) {
      // The 346x260 scene centred in each sensor, and the IPs rebuilt for it
      // (run --sensor): identical events, so the ratio is what the larger
      // arrays cost (memory footprint, clearing), not different content.
      const std::string f = synthetic_stream({5e6, 346, 260, 1'000'000 / scale, 7, w, h}, b.work);
      Child c = b.platform(f, edflow::ref::sensor_assignments(fmt::format("{}x{}", w, h), "bench"));
      json t = throughput(c, fmt::format("5 Meps synthetic at {}x{}", w, h));
      t["corners"] = c.ok ? c.report["output"]["registers"]["sfast"]["corners"] : json();
      const double per_event = c.cpu_s / std::max(1.0, t["events"].get<double>());
      if (base == 0) base = per_event;
      t["cost_ratio_vs_346x260"] = per_event / base;
      t["outside_sensor"] = c.ok ? c.report["output"]["replay"]["outside_sensor"] : json();
      s[fmt::format("{}x{}", w, h)] = t;
    }
  }
  if (want("rss")) {
    for (uint64_t n : {uint64_t{1'000'000} / scale, long_events / scale}) {
      const std::string f = synthetic_stream({1e6, 346, 260, n}, b.work);
      o["rss"][fmt::format("{}", n)] = throughput(b.platform(f, {}), "1 Meps synthetic, peak RSS");
    }
  }
  if (want("kernels")) {
    o["kernels"]["sad_block_match"] = sad_block_match(0.3, quick ? 1 : 3);
    o["kernels"]["sfast_check"] = sfast_check(demo);
    o["kernels"]["reader_evt3"] = reader_speed(repeated_recording(demo, b.work, 1'000'000 / scale));
    o["kernels"]["reader_aedat4"] = reader_speed(demo);
  }

  // The table: one line per figure.
  std::cout << fmt::format("{:<44} {:>12} {:>10} {:>9} {:>14}\n", "run", "events", "cpu s", "RSS MB", "events/s");
  for (const char* group : {"real", "synth", "dense", "sensor", "rss"}) {
    if (!o.contains(group)) continue;
    for (auto& [k, t] : o[group].items())
      std::cout << fmt::format("{:<44} {:>12.0f} {:>10.2f} {:>9.1f} {:>14.0f}{}\n", t["what"].get<std::string>(),
                               t["events"].get<double>(), t["cpu_s"].get<double>(), t["rss_mb"].get<double>(),
                               t["events_per_s"].get<double>(),
                               t.contains("flow_vectors_per_s")
                                   ? fmt::format("  ({:.0f} flow vectors/s)", t["flow_vectors_per_s"].get<double>())
                                   : std::string(t["ok"].get<bool>() ? "" : "  FAILED"));
  }
  if (o.contains("ratios")) std::cout << "ratios: " << o["ratios"].dump() << "\n";
  if (o.contains("kernels")) std::cout << "kernels: " << o["kernels"].dump() << "\n";
  if (!json_out.empty()) std::ofstream(json_out) << o.dump(2) << "\n";
  return 0;
}
