// edflow-vp fifo-size: every advised depth is minimal (one less loses
// something or breaks the tolerance) and the joint configuration loses
// nothing, each checked here by full runs of `edflow-vp run` judged by this
// test itself from the reports (not by the tool's own verdict).
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "tests/support/run_tool.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kSample = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-sample.aedat4";
// A short window of a shared recording; a stream every event of which is on
// another row (the AER worst case) played 4x faster (16 Meps), which fills
// the DVS FIFO.
const std::string kSources = "--input " + kSample + " --to 40000";
const std::string kStress = "--generate rows:rate_meps=4,events=1500 --time-scale 4";

// `edflow-vp ARGS`: what it printed; its exit code in *code.
std::string sh(const std::string& args, int* code) {
  const edflow::test::ToolOutput o = edflow::test::run_tool(args);
  *code = o.code;
  return o.text;
}

json run(const std::string& source, const std::string& sets) {
  const fs::path r = fs::temp_directory_path() / ("edflow_fs_test_" + std::to_string(::getpid()) + ".json");
  int code = 0;
  const std::string out = sh("run --quiet --report " + r.string() + " " + source + sets, &code);
  std::ifstream in(r);
  json j = in ? json::parse(in, nullptr, false) : json();
  fs::remove(r);
  if (code != 0) j["failed"] = out;
  return j;
}

// What this test calls "as good as the as-built run": no more drops at any
// place for any reason, the same output events/s and p99 latency.
bool as_good(const json& probe, const json& base) {
  if (probe.contains("failed") || probe["run"]["status"] != "completed") return false;
  std::map<std::string, uint64_t> before;
  for (const auto& d : base["drops"]) before[d["place"].get<std::string>() + d["reason"].get<std::string>()] += d["count"].get<uint64_t>();
  for (const auto& d : probe["drops"])
    if (d["count"].get<uint64_t>() > before[d["place"].get<std::string>() + d["reason"].get<std::string>()]) return false;
  auto rate = [](const json& r) {
    return r["output"]["host"]["events"].get<double>() / r["run"]["simulated_time_s"].get<double>();
  };
  return rate(probe) >= rate(base) && probe["output"]["host"]["latency_us"]["p99"] <= base["output"]["host"]["latency_us"]["p99"];
}

// fifo-size on demo01's first 20 ms for these --fifo arguments: its JSON,
// its CSV (the temporary files removed) and what it printed.
struct Sized {
  json r;
  std::string csv, out;
};
Sized size_demo01_window(const std::string& tag, const std::string& fifos) {
  const std::string stem = "edflow_fifo_size_" + tag + "_" + std::to_string(::getpid());
  const fs::path j = fs::temp_directory_path() / (stem + ".json");
  const fs::path c = fs::temp_directory_path() / (stem + ".csv");
  int code = 0;
  const std::string out = sh("fifo-size -q -j 2 --json " + j.string() + " --csv " + c.string() + " --input " +
                                 std::string(EDFLOW_SHARED_DIR) + "/data/davis346-emlb-demo01.aedat4 --to 20000 " + fifos,
                             &code);
  EXPECT_EQ(code, 0) << out;
  std::ifstream in(j), cin(c);
  Sized sized{json::parse(in, nullptr, false),
              std::string((std::istreambuf_iterator<char>(cin)), std::istreambuf_iterator<char>()), out};
  fs::remove(j);
  fs::remove(c);
  return sized;
}

}  // namespace

TEST(FifoSize, AdvisedDepthsAreMinimalAndTheJointRunLosesNothing) {
  const fs::path j = fs::temp_directory_path() / ("edflow_fifo_size_" + std::to_string(::getpid()) + ".json");
  int code = 0;
  const std::string out = sh("fifo-size -q -j 2 --run-timeout 10 --json " + j.string() + " --input " + kSample +
                                 " --to 40000", &code);
  ASSERT_EQ(code, 0) << out;
  std::ifstream in(j);
  const json r = json::parse(in);
  fs::remove(j);
  ASSERT_TRUE(r["joint"]["confirmed"].get<bool>()) << r.dump(2);
  const json base = run(kSources, "");
  std::string joint_sets;
  bool some_smaller = false;
  for (const auto& f : r["fifos"]) {
    if (f.contains("not_exercised")) continue;  // not in the run: no depth advised, as built in the joint run
    const std::string name = f["name"];
    const int adv = f["advised"], joint = f["joint"];
    ASSERT_LE(adv, f["as_built"].get<int>()) << name;
    ASSERT_GE(joint, adv) << name;
    joint_sets += " --set " + name + "=" + std::to_string(joint);
    if (f.contains("level")) joint_sets += " --set " + f["level"].get<std::string>();
    some_smaller |= adv < f["as_built"].get<int>();
    if (adv <= 1 || f.contains("level")) continue;  // the range minimum, or a depth with a scaled level
    EXPECT_FALSE(as_good(run(kSources, " --set " + name + "=" + std::to_string(adv - 1)), base))
        << name << ": depth " << adv - 1 << " is as good as the as-built run, so " << adv << " is not minimal";
  }
  EXPECT_TRUE(some_smaller) << "every FIFO advised at its as-built depth: the search found nothing";
  EXPECT_TRUE(as_good(run(kSources, joint_sets), base)) << "the joint configuration loses:" << joint_sets;
}

TEST(FifoSize, AStressStreamGetsMinimalDepthsToo) {
  const fs::path j = fs::temp_directory_path() / ("edflow_fifo_size_s_" + std::to_string(::getpid()) + ".json");
  int code = 0;
  const std::string out = sh("fifo-size -q -j 2 --run-timeout 10 --json " + j.string() + " " + kStress, &code);
  ASSERT_EQ(code, 0) << out;
  std::ifstream in(j);
  const json r = json::parse(in);
  fs::remove(j);
  EXPECT_TRUE(r["joint"]["confirmed"].get<bool>()) << r.dump(2);
  const json base = run(kStress, "");
  for (const auto& f : r["fifos"]) {
    if (f.contains("not_exercised")) continue;
    const int adv = f["advised"];
    if (adv <= 1 || f.contains("level")) continue;
    EXPECT_FALSE(as_good(run(kStress, " --set " + f["name"].get<std::string>() + "=" + std::to_string(adv - 1)), base))
        << f["name"] << " at " << adv - 1;
  }
}

TEST(FifoSize, BadInputIsNamed) {
  int code = 0;
  const std::string out = sh("fifo-size -q --input /nonexistent.aedat4", &code);
  EXPECT_NE(code, 0);
  EXPECT_NE(out.find("/nonexistent.aedat4"), std::string::npos) << out;
  EXPECT_NE(sh("fifo-size -q", &code).find("--input"), std::string::npos);
}

// A plain run (no firmware) has no PS, so the UART FIFO is not in its
// report: depth 1 would "lose nothing" vacuously. fifo-size must not probe
// it, must say why, and must leave it at its as-built depth in the joint run.
TEST(FifoSize, AFifoNotInThePlainRunIsNotExercised) {
  const auto [r, csv, out] = size_demo01_window("u", "--fifo ps.uart_fifo --fifo edflow.fifo.output");
  ASSERT_TRUE(r.is_object());
  ASSERT_EQ(r["fifos"].size(), 2u) << r.dump(2);
  const json& u = r["fifos"][0]["name"] == "ps.uart_fifo" ? r["fifos"][0] : r["fifos"][1];
  ASSERT_EQ(u["name"], "ps.uart_fifo");
  EXPECT_TRUE(u["advised"].is_null()) << u.dump(2);
  EXPECT_TRUE(u["joint"].is_null()) << u.dump(2);
  EXPECT_EQ(u["probes"], 0) << u.dump(2);
  ASSERT_TRUE(u.contains("not_exercised")) << u.dump(2);
  const std::string why = u["not_exercised"];
  EXPECT_NE(why.find("ps.uart_fifo"), std::string::npos) << why;
  EXPECT_NE(why.find("firmware"), std::string::npos) << why;
  EXPECT_NE(out.find("not exercised"), std::string::npos) << out;
  EXPECT_NE(csv.find("ps.uart_fifo,64,,,"), std::string::npos) << csv;
  // The other FIFO is sized as before, and the joint run leaves the UART
  // FIFO out (its as-built depth).
  const json& o = r["fifos"][0]["name"] == "ps.uart_fifo" ? r["fifos"][1] : r["fifos"][0];
  EXPECT_TRUE(o["advised"].is_number()) << o.dump(2);
  EXPECT_GT(o["probes"].get<int>(), 0) << o.dump(2);
  EXPECT_TRUE(r["joint"]["confirmed"].get<bool>()) << r.dump(2);
  // Probes: the re-timed output FIFO's; the full runs are the as-built run
  // and the joint confirmation only.
  EXPECT_EQ(r["method"]["full_run_probes"], 2) << r["method"].dump(2);
}

// With a console script the PS runs its firmware in every probe, so the
// UART FIFO is exercised: a burst of 30 keystrokes at once needs 30 places
// (the test checks both sides itself, from the runs' UART overruns), sized
// by full runs (the re-timer replays plain runs only).
TEST(FifoSize, WithAScriptTheUartFifoIsSizedByFullRuns) {
  const std::string id = std::to_string(::getpid());
  const fs::path keys = fs::temp_directory_path() / ("edflow_fifo_size_keys_" + id + ".txt");
  std::ofstream(keys) << "at 1 ms keys \"" << std::string(30, 'h') << "\"\n";
  const std::string src = "--input " + kSample + " --to 40000 --firmware host --script " + keys.string();
  const fs::path j = fs::temp_directory_path() / ("edflow_fifo_size_ps_" + id + ".json");
  int code = 0;
  const std::string out = sh("fifo-size -q -j 2 --json " + j.string() + " --fifo ps.uart_fifo " + src, &code);
  ASSERT_EQ(code, 0) << out;
  std::ifstream in(j);
  const json r = json::parse(in);
  fs::remove(j);
  const json& u = r["fifos"][0];
  ASSERT_FALSE(u.contains("not_exercised")) << u.dump(2);
  EXPECT_EQ(r["method"]["retimed_probes"], 0) << r["method"].dump(2);
  EXPECT_EQ(r["method"]["full_run_probes"], u["probes"].get<int>() + 2) << r.dump(2);  // + as built and joint
  const int adv = u["advised"];
  auto overruns = [&](int depth) {
    const json run_r = run(src, " --set ps.uart_fifo=" + std::to_string(depth));
    return run_r["output"]["ps"]["uart"]["overruns"].get<int>();
  };
  EXPECT_EQ(adv, 30) << u.dump(2);
  EXPECT_EQ(overruns(adv), 0);
  EXPECT_GT(overruns(adv - 1), 0);
  // A lost character is one of the run's drops, as every other loss (the
  // report's "drops": place, reason, count, the first one).
  const json lossy = run(src, " --set ps.uart_fifo=" + std::to_string(adv - 1));
  bool listed = false;
  for (const auto& d : lossy["drops"])
    if (d["place"] == "ps_subsystem.uart" && d["reason"] == "rx_fifo_full") {
      listed = true;
      EXPECT_EQ(d["count"], lossy["output"]["ps"]["uart"]["overruns"]) << d.dump();
      EXPECT_TRUE(d["first"]["byte_index"].is_number()) << d.dump();
    }
  EXPECT_TRUE(listed) << lossy["drops"].dump(2);
  fs::remove(keys);
}

// The savings are the resource model's (`edflow-vp resources --json`, as
// built less at the joint depths): LUT and FF of Table 6.5's total too,
// where the HLS streams are (edflow.fifo.abmof_event: shift registers),
// and, apart, the USB FIFO's row usb.fifo, whose block RAM 2 words instead
// of 16384 frees although the total does not count it.
TEST(FifoSize, SavingsAreTheResourceModelsInLutsAndForTheUsbFifo) {
  const auto [r, csv, out] = size_demo01_window("r", "--fifo edflow.fifo.abmof_event --fifo usb.fifo_depth");
  ASSERT_TRUE(r.is_object());
  // `resources --json --set ...`: Table 6.5's total (the rows without a dot)
  // and the usb.fifo row.
  auto model = [](const std::string& sets) {
    int rc = 0;
    const std::string text = sh("resources --json" + sets, &rc);
    EXPECT_EQ(rc, 0) << text;
    const json m = json::parse(text)["resources"];
    json total = {{"lut", 0.0}, {"ff", 0.0}, {"bram18k", 0}};
    for (const auto& [row, v] : m.items())
      if (row.find('.') == std::string::npos)
        for (const char* f : {"lut", "ff", "bram18k"}) total[f] = total[f].get<double>() + v[f].get<double>();
    return json{{"total", total}, {"usb_fifo", m["usb.fifo"]}};
  };
  const json as_built = model("");
  std::string joint_sets;
  ASSERT_EQ(r["fifos"].size(), 2u) << r.dump(2);
  for (const auto& f : r["fifos"]) {
    std::string set = " --set " + f["name"].get<std::string>() + "=" + std::to_string(f["joint"].get<int>());
    if (f.contains("level")) set += " --set " + f["level"].get<std::string>();  // usb.throttle_level below it
    joint_sets += set;
    const json with = model(set);
    ASSERT_TRUE(f["lut_saved"].is_number()) << f.dump(2);
    for (const char* fig : {"lut", "ff", "bram18k"}) {
      const std::string key = std::string(fig) + "_saved";
      EXPECT_NEAR(f[key].get<double>(), as_built["total"][fig].get<double>() - with["total"][fig].get<double>(), 1e-6)
          << f.dump(2);
      EXPECT_NEAR(f["usb_fifo"][key].get<double>(),
                  as_built["usb_fifo"][fig].get<double>() - with["usb_fifo"][fig].get<double>(), 1e-6)
          << f.dump(2);
    }
  }
  const json& e = r["fifos"][0]["name"] == "usb.fifo_depth" ? r["fifos"][1] : r["fifos"][0];
  const json& u = r["fifos"][0]["name"] == "usb.fifo_depth" ? r["fifos"][0] : r["fifos"][1];
  ASSERT_LT(e["joint"].get<int>(), 30) << e.dump(2);  // so its shift registers shrink
  EXPECT_GT(e["lut_saved"].get<double>(), 0) << e.dump(2);
  EXPECT_GT(u["usb_fifo"]["bram18k_saved"].get<int>(), 0) << u.dump(2);
  EXPECT_EQ(u["bram18k_saved"], 0) << u.dump(2);  // outside the total
  const json& jt = r["joint"];
  const json with = model(joint_sets);
  EXPECT_NEAR(jt["lut_saved"].get<double>(), as_built["total"]["lut"].get<double>() - with["total"]["lut"].get<double>(),
              1e-6) << jt.dump(2);
  EXPECT_EQ(jt["bram18k_saved"].get<int>(),
            as_built["total"]["bram18k"].get<int>() - with["total"]["bram18k"].get<int>()) << jt.dump(2);
  EXPECT_EQ(jt["usb_fifo"]["bram18k_saved"].get<int>(), as_built["usb_fifo"]["bram18k"].get<int>() -
                                                            with["usb_fifo"]["bram18k"].get<int>()) << jt.dump(2);
  EXPECT_NE(csv.find("lut_saved"), std::string::npos) << csv;
  EXPECT_NE(csv.find("usb_fifo_bram18k_saved"), std::string::npos) << csv;
}
