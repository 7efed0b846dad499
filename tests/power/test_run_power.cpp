// edflow-vp run --power end to end: a quiet and a busy stretch of the same
// real recording differ only in the activity-proportional part, and the
// report holds the power and resource sections. --power-timeline: the
// windows add up to the whole run, follow the activity, do not depend on
// temporal decoupling, and a bad window length is refused.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/run_tool.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json run(const std::string& args) { return edflow::test::run_edflow("--power " + args); }

const std::string kRecording = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-emlb-demo01.aedat4";

fs::path temp(const std::string& name) {
  static int serial = 0;
  return fs::temp_directory_path() /
         ("edflow_power_" + std::to_string(::getpid()) + "_" + std::to_string(serial++) + "_" + name);
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The timeline CSV as columns of numbers by header name.
struct Csv {
  std::map<std::string, std::vector<double>> col;
  size_t rows = 0;
};

Csv parse_csv(const std::string& text) {
  Csv c;
  std::istringstream in(text);
  std::string line, cell;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::istringstream h(line); std::getline(h, cell, ',');) names.push_back(cell);
  while (std::getline(in, line)) {
    size_t i = 0;
    for (std::istringstream r(line); std::getline(r, cell, ','); ++i) c.col[names.at(i)].push_back(std::stod(cell));
    EXPECT_EQ(i, names.size()) << line;
    ++c.rows;
  }
  return c;
}

// Runs with a power timeline; returns the report, the CSV text in *csv.
json run_timeline(const std::string& args, double window_us, std::string* csv) {
  const fs::path f = temp("timeline.csv");
  const json r = run("--power-timeline " + f.string() + " --power-window-us " +
                     std::to_string(window_us) + " " + args);
  *csv = slurp(f);
  fs::remove(f);
  return r;
}

// An RPG text stream: `quiet_ms` at one event per ms, then `busy_ms` at
// `busy_eps` events/s, pseudo-random pixels (the same every run).
fs::path quiet_then_busy(int quiet_ms, int busy_ms, double busy_eps) {
  const fs::path p = temp("quiet_then_busy.txt");
  std::ofstream f(p);
  f << "346 260\n";
  uint32_t s = 12345;
  const auto next = [&s] { return s = s * 1664525u + 1013904223u; };
  const auto event = [&](double t_s) {
    f << t_s << " " << next() % 346 << " " << next() % 260 << " " << (next() >> 31) << "\n";
  };
  for (int ms = 0; ms < quiet_ms; ++ms) event(ms * 1e-3);
  const long n = static_cast<long>(busy_eps * busy_ms * 1e-3);
  for (long i = 0; i < n; ++i) event(quiet_ms * 1e-3 + static_cast<double>(i) / busy_eps);
  return p;
}

double sum(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s;
}

}  // namespace

TEST(RunPower, QuietAndBusyDifferOnlyInActivity) {
  if (!fs::exists(kRecording)) GTEST_SKIP() << "no " << kRecording;
  const json busy = run("-i " + kRecording + " --to 100000");
  const json quiet = run("-i " + kRecording + " --to 100000 --crop 0,0,48,48");
  ASSERT_TRUE(busy.contains("power") && quiet.contains("power"));
  const auto& b = busy["power"]["power"];
  const auto& q = quiet["power"]["power"];
  EXPECT_GT(busy["run"]["events_in"].get<double>(), 5 * quiet["run"]["events_in"].get<double>());
  EXPECT_GT(b["activity_w"].get<double>(), 2 * q["activity_w"].get<double>());
  EXPECT_DOUBLE_EQ(b["idle_w"].get<double>(), q["idle_w"].get<double>());
  EXPECT_DOUBLE_EQ(b["fixed_w"].get<double>(), q["fixed_w"].get<double>());
  EXPECT_NEAR(b["total_dynamic_w"].get<double>() - q["total_dynamic_w"].get<double>(),
              b["activity_w"].get<double>() - q["activity_w"].get<double>(), 1e-9);
  // Real activity: BRAM, SAD and USB work was counted from the PEs' statistics.
  EXPECT_GT(busy["power"]["activity"]["abmof.rw_slices"]["bram18k_read"].get<double>(), 0);
  EXPECT_GT(busy["power"]["activity"]["abmof.col_sad"]["sad_dsp"].get<double>(), 0);
  EXPECT_GT(busy["power"]["activity"]["usb"]["usb_byte"].get<double>(), 0);
  EXPECT_EQ(busy["power"]["resources"]["abmof"]["bram18k"].get<int>(), 348);
}

// Energy summed over the windows is the whole run's: the constant parts
// (static, clock, fixed) because the windows tile the run, the activity part
// because every counted action is in exactly one window.
TEST(RunPowerTimeline, WindowsAddUpToTheWholeRun) {
  if (!fs::exists(kRecording)) GTEST_SKIP() << "no " << kRecording;
  std::string text;
  const json r = run_timeline("-i " + kRecording + " --to 60000", 7000, &text);
  ASSERT_TRUE(r.contains("power"));
  const Csv c = parse_csv(text);
  const double T = r["run"]["simulated_time_s"].get<double>();
  ASSERT_EQ(c.rows, static_cast<size_t>(std::ceil(T / 7e-3)));
  EXPECT_EQ(r["power"]["timeline"]["windows"].get<size_t>(), c.rows);
  EXPECT_EQ(r["power"]["timeline"]["window_us"].get<double>(), 7000);
  EXPECT_DOUBLE_EQ(c.col.at("t_start_s").front(), 0.0);
  EXPECT_NEAR(c.col.at("t_end_s").back(), T, 1e-12);
  std::vector<double> dt;
  for (size_t i = 0; i < c.rows; ++i) dt.push_back(c.col.at("t_end_s")[i] - c.col.at("t_start_s")[i]);
  const auto energy = [&](const std::string& name) {
    double e = 0;
    for (size_t i = 0; i < c.rows; ++i) e += c.col.at(name)[i] * dt[i];
    return e;
  };
  const auto& p = r["power"]["power"];
  const double whole = (p["total_dynamic_w"].get<double>() + p["static_w"].get<double>()) * T;
  EXPECT_NEAR(sum(c.col.at("energy_j")), whole, 1e-6 * whole);
  EXPECT_NEAR(energy("activity_w"), p["activity_w"].get<double>() * T, 1e-6 * p["activity_w"].get<double>() * T);
  for (const char* m : {"aer", "sfast", "abmof", "abmof.rw_slices", "abmof.col_sad", "usb"}) {
    SCOPED_TRACE(m);
    const double a = p["modules"][m]["activity_w"].get<double>() * T;
    EXPECT_GT(a, 0);
    EXPECT_NEAR(energy(std::string(m) + ".activity_w"), a, 1e-6 * a);
  }
  EXPECT_EQ(sum(c.col.at("events_in")), r["run"]["events_in"].get<double>());
}

// A quiet stretch then a busy one: the busy windows burn more activity
// power in every module the events go through; static, clock and the fixed
// blocks do not move.
TEST(RunPowerTimeline, BusyWindowsBurnMoreThanQuietOnesStaticAndClockStayFlat) {
  const fs::path in = quiet_then_busy(50, 50, 400000);
  std::string text;
  run_timeline("-i " + in.string(), 10000, &text);
  fs::remove(in);
  const Csv c = parse_csv(text);
  ASSERT_GE(c.rows, 10u);
  for (const char* m : {"activity_w", "aer.activity_w", "sfast.activity_w", "abmof.rw_slices.activity_w",
                        "abmof.streams.activity_w", "usb.activity_w"}) {
    SCOPED_TRACE(m);
    double quiet = 0, busy = 1e300;
    for (size_t i = 0; i < 5; ++i) quiet = std::max(quiet, c.col.at(m)[i]);
    for (size_t i = 5; i < 10; ++i) busy = std::min(busy, c.col.at(m)[i]);
    EXPECT_GT(busy, 10 * quiet);
  }
  for (auto& [name, v] : c.col) {
    const bool flat = name.find("static_w") != std::string::npos ||
                      name.find("clock_w") != std::string::npos || name == "ps7_w" ||
                      name == "clocking_w" || name == "other_pl_w";
    if (!flat) continue;
    SCOPED_TRACE(name);
    for (double x : v) EXPECT_EQ(x, v.front());
  }
  EXPECT_GT(c.col.at("abmof.clock_w").front(), 0);
}

// Actions are bucketed by their own simulated time, so how far the PEs run
// ahead of the kernel does not matter: the same CSV, byte for byte.
TEST(RunPowerTimeline, SameWithAndWithoutTemporalDecoupling) {
  if (!fs::exists(kRecording)) GTEST_SKIP() << "no " << kRecording;
  std::string decoupled, lockstep;
  run_timeline("-i " + kRecording + " --to 40000 --set quantum_us=1000", 2000, &decoupled);
  run_timeline("-i " + kRecording + " --to 40000 --set quantum_us=0", 2000, &lockstep);
  ASSERT_GT(decoupled.size(), 1000u);
  EXPECT_EQ(decoupled, lockstep);
}

TEST(RunPowerTimeline, BadWindowLengthIsAClearError) {
  const auto fails = [&](const std::string& args, const std::string& says) {
    edflow::test::ToolOptions stderr_only;
    stderr_only.stderr_only = true;
    const auto r = edflow::test::run_tool("run --quiet " + args, stderr_only);
    EXPECT_NE(r.code, 0) << args;
    EXPECT_NE(r.text.find(says), std::string::npos) << args << ": " << r.text;
  };
  const fs::path never = temp("never.csv");
  const std::string out = "--generate row:events=100 --power-timeline " + never.string();
  fails(out + " --power-window-us 0", "--power-window-us");
  fails(out + " --power-window-us -3", "--power-window-us");
  fails(out + " --power-window-us abc", "--power-window-us");
  fails(out + " --power-window-us 1e12", "--power-window-us");
  fails("--generate row:events=100 --power-window-us 100", "--power-timeline");  // no timeline
  // 0.2 s of simulated time in 1 us windows: more windows than are kept,
  // said with what to change; no CSV is written.
  fails("--generate row:events=20000,rate_meps=0.1 --power-timeline " + never.string() +
            " --power-window-us 1",
        "longer --power-window-us");
  EXPECT_FALSE(fs::exists(never));
}

// "On a 1280x720 sensor, what breaks first?": the slice memories no longer
// fit the XC7Z100's 1510 BRAM18K, and the report says so as a finding;
// the as-built design fits, with its use of the part in the report.
TEST(RunPower, DesignLargerThanThePartIsAFinding) {
  const json big = run("--sensor 1280x720 --generate random:events=2000,width=1280,height=720");
  ASSERT_FALSE(big.is_discarded());
  const json& u = big["power"]["utilisation"];
  EXPECT_EQ(u["bram18k"]["available"], 1510);
  EXPECT_GT(u["bram18k"]["used"].get<double>(), 1510);
  bool found = false;
  for (const auto& f : big["findings"]) found = found || f["code"] == "power.exceeds_device";
  EXPECT_TRUE(found) << big["findings"].dump();

  const json small = run("--generate random:events=2000");
  ASSERT_FALSE(small.is_discarded());
  EXPECT_EQ(small["power"]["utilisation"]["bram18k"]["used"], 389);  // 348 + 32 + 9 (Table 6.5: 390)
  for (const auto& f : small["findings"]) EXPECT_NE(f["code"], "power.exceeds_device");
  // An ASIC has no capacity to exceed.
  const json asic = run("--power-profile asic-28nm --sensor 1280x720 --generate random:events=2000,width=1280,height=720");
  ASSERT_FALSE(asic.is_discarded());
  EXPECT_FALSE(asic["power"]["utilisation"].contains("bram18k"));
}

// abmof.scales reaches --power and `edflow-vp resources` alike: the slice
// RAMs and SAD DSPs of the scales built (256 + 60 + 32 BRAM18K, 525 + 91 +
// 49 DSPs, + 4 outside the SADs), and the run's slice-RAM activity comes
// only from the scales there are.
TEST(RunPower, ScalesChangeBramAndDspByTheirShare) {
  const int64_t bram[] = {256, 316, 348}, dsp[] = {529, 620, 669};
  for (int n = 1; n <= 3; ++n) {
    SCOPED_TRACE(n);
    const std::string set = " --set abmof.scales=" + std::to_string(n);
    const json r = run("--generate random:events=2000" + set);
    ASSERT_FALSE(r.is_discarded());
    const auto& res = r["power"]["resources"]["abmof"];
    EXPECT_EQ(res["bram18k"].get<int64_t>(), bram[n - 1]);
    EXPECT_EQ(res["dsp"].get<int64_t>(), dsp[n - 1]);
    for (int s = 0; s < 3; ++s)
      EXPECT_EQ(r["stats"].contains("top.edflow.abmof.s" + std::to_string(s) + ".rw_slices"), s < n);

    edflow::test::ToolOptions stdout_json;  // stderr kept out of the JSON
    stdout_json.stderr_only = true;
    const fs::path out = temp("resources.json");
    const auto res_run = edflow::test::run_tool("resources --json" + set + " > " + out.string(), stdout_json);
    ASSERT_EQ(res_run.code, 0) << set << ": " << res_run.text;
    const json est = json::parse(slurp(out), nullptr, false);
    fs::remove(out);
    ASSERT_FALSE(est.is_discarded());
    EXPECT_EQ(est["resources"]["abmof"]["bram18k"].get<int64_t>(), bram[n - 1]);
    EXPECT_EQ(est["resources"]["abmof"]["dsp"].get<int64_t>(), dsp[n - 1]);
  }
}

// Every block of every platform configuration declares its power where it
// is built (sim/power_decl.h): a run whose statistics hold a counter no
// declaration prices stops naming its group, so each configuration below
// running --power (and its windows) is the check. The firmware's register
// files and the PS, the playback-free USB control path, fewer scales and
// the thesis variant each build blocks the default run does not.
TEST(RunPower, EveryBlockOfEveryConfigurationDeclaresItsPower) {
  const fs::path keys = temp("keys.txt"), ep0 = temp("ep0.txt"), tl = temp("tl.csv");
  std::ofstream(keys) << "at 0 ms show k\nat 1 ms set k 1000\n";
  std::ofstream(ep0) << "at 0 ms read sfast.threshold\nat 1 ms write sfast.config 0x504\n";
  const std::string gen = "--generate random:rate_meps=1,events=2000 ";
  for (const std::string& extra :
       {std::string("--firmware host --script ") + keys.string() + " --usb-control " + ep0.string(),
        std::string("--variant thesis"), std::string("--set abmof.scales=2"),
        std::string("--set abmof.timing.reorder=false --power-timeline ") + tl.string()}) {
    const json r = run(gen + extra);
    ASSERT_TRUE(r.contains("power")) << extra;
    // Nothing falls to a catch-all module by its name.
    EXPECT_GT(r["power"]["activity"]["aer"]["aer_handshake"].get<double>(), 0) << extra;
    EXPECT_GT(r["power"]["activity"]["abmof.rw_slices"]["bram18k_read"].get<double>(), 0) << extra;
  }
  for (const auto& p : {keys, ep0, tl}) fs::remove(p);
}
