// The traces of a run (issue 20): --timeline is Chrome / Perfetto
// trace-event JSON (object format; every event has the fields its phase
// needs), --vcd a value change dump (header, declared identifiers, times
// in order, values of their declared width), --dot the PE/FIFO graph.
// Each stays within its window and its record bound, and is complete
// after Ctrl-C and after an input error.
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "tests/support/run_tool.h"
#include "tests/support/spawn_tool.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kSample = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-sample.aedat4";
const std::string kDemo = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-emlb-demo01.aedat4";

fs::path tmp(const std::string& name) {
  return fs::temp_directory_path() / ("edflow_trace_" + std::to_string(::getpid()) + "_" + name);
}

std::string text_of(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

int run(const std::string& args) { return edflow::test::run_tool("run --quiet " + args).code; }

// The trace-event format's rules for the phases written; returns the events.
json check_timeline(const fs::path& p, double from_us, double to_us) {
  const json j = json::parse(text_of(p), nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << p << " is not JSON";
  if (j.is_discarded()) return json::array();
  EXPECT_EQ(j["displayTimeUnit"], "ns");
  EXPECT_TRUE(j["traceEvents"].is_array());
  for (const auto& e : j["traceEvents"]) {
    EXPECT_TRUE(e["name"].is_string()) << e;
    EXPECT_TRUE(e["pid"].is_number_integer()) << e;
    const std::string ph = e["ph"];
    EXPECT_TRUE(ph == "X" || ph == "i" || ph == "C" || ph == "M" || ph == "s" || ph == "f") << e;
    if (ph == "M") {
      EXPECT_TRUE(e["args"]["name"].is_string()) << e;
      continue;
    }
    EXPECT_TRUE(e["ts"].is_number()) << e;
    EXPECT_GE(e["ts"].get<double>(), from_us) << e;
    EXPECT_LT(e["ts"].get<double>(), to_us) << e;
    if (ph == "X") {
      EXPECT_TRUE(e["tid"].is_number_integer()) << e;
      EXPECT_GE(e["dur"].get<double>(), 0.0) << e;
    }
    if (ph == "i") {
      EXPECT_TRUE(e["s"] == "t" || e["s"] == "p" || e["s"] == "g") << e;
    }
    if (ph == "C") {
      for (auto& [k, v] : e["args"].items()) EXPECT_TRUE(v.is_number()) << e;
    }
    if (ph == "s" || ph == "f") {  // flow: start and end share an id
      EXPECT_TRUE(e["id"].is_number_integer()) << e;
      EXPECT_TRUE(e["tid"].is_number_integer()) << e;
    }
  }
  return j;
}

// Header, identifiers, time order and widths of a VCD file; returns the
// declared variables by identifier (name and width).
std::map<std::string, std::pair<std::string, int>> check_vcd(const fs::path& p) {
  std::map<std::string, std::pair<std::string, int>> vars;
  std::ifstream f(p);
  std::string line;
  bool defs_done = false, timescale = false;
  long long last_t = -1;
  int values = 0;
  std::vector<std::string> scope;
  while (std::getline(f, line)) {
    std::istringstream ls(line);
    std::string w;
    ls >> w;
    if (!defs_done) {
      if (w == "$timescale") timescale = line.find("1ps") != std::string::npos;
      if (w == "$scope") {
        std::string kind, name;
        ls >> kind >> name;
        scope.push_back(name);
      }
      if (w == "$upscope") scope.pop_back();
      if (w == "$var") {
        std::string type, id, name;
        int width = 0;
        ls >> type >> width >> id >> name;
        EXPECT_FALSE(scope.empty()) << line;
        std::string full;
        for (auto& s : scope) full += s + ".";
        vars[id] = {full + name, width};
      }
      if (w == "$enddefinitions") defs_done = true;
      continue;
    }
    if (w.empty() || w == "$dumpvars" || w == "$end") continue;
    if (w[0] == '#') {
      const long long t = std::stoll(w.substr(1));
      EXPECT_GE(t, last_t) << "times out of order: " << line;
      last_t = t;
      continue;
    }
    EXPECT_EQ(w[0], 'b') << line;
    std::string id;
    ls >> id;
    EXPECT_TRUE(vars.count(id)) << "undeclared identifier: " << line;
    if (w != "bx") {  // unknown (a register before its first write)
      EXPECT_EQ(static_cast<int>(w.size()) - 1, vars[id].second) << line;
      EXPECT_EQ(w.find_first_not_of("01", 1), std::string::npos) << line;
    }
    ++values;
  }
  EXPECT_TRUE(timescale);
  EXPECT_TRUE(defs_done);
  EXPECT_GT(values, 0);
  return vars;
}

}  // namespace

TEST(Traces, TimelineVcdAndDotOfAWindow) {
  const auto tl = tmp("w.json"), vcd = tmp("w.vcd"), dot = tmp("w.dot");
  ASSERT_EQ(run("--input " + kDemo + " --to 45000 --timeline " + tl.string() + " --vcd " + vcd.string() +
                " --dot " + dot.string() + " --trace-from-us 40000 --trace-to-us 43000"),
            0);
  const json j = check_timeline(tl, 40000, 43000);  // corners from 30 ms on
  std::map<int, std::string> tracks;
  std::set<std::string> counters, instants;
  for (const auto& e : j["traceEvents"]) {
    if (e["ph"] == "M" && e["name"] == "thread_name") tracks[e["tid"].get<int>()] = e["args"]["name"];
    if (e["ph"] == "C") counters.insert(e["name"].get<std::string>());
    if (e["ph"] == "i") instants.insert(e["name"].get<std::string>());
  }
  bool matched_slice = false;
  for (const auto& e : j["traceEvents"])
    if (e["ph"] == "X" && e["name"] == "matched" && tracks[e["tid"].get<int>()] == "top.edflow.abmof.s1.reorder_stream")
      matched_slice = matched_slice || e["dur"].get<double>() >= 1.0;  // 100 cycles: 1 us
  EXPECT_TRUE(matched_slice);
  EXPECT_TRUE(counters.count("top.edflow.abmof.s1.columns"));
  const auto vars = check_vcd(vcd);
  std::set<std::string> names;
  for (auto& [id, v] : vars) names.insert(v.first);
  EXPECT_TRUE(names.count("top.edflow.abmof.s1.columns.level"));
  EXPECT_TRUE(names.count("top.edflow.abmof.s1.reorder_stream.state"));
  const std::string g = text_of(dot);
  EXPECT_EQ(g.rfind("digraph", 0), 0u);
  EXPECT_NE(g.find("\"top.edflow.abmof.s1.col_sad\" -> \"top.edflow.abmof.s1.row_summer\""), std::string::npos) << g;
  for (auto& p : {tl, vcd, dot}) fs::remove(p);
}

TEST(Traces, RotationsDropsAndSelectedSignals) {
  const auto tl = tmp("r.json"), vcd = tmp("r.vcd");
  ASSERT_EQ(run("--input " + kSample + " --time-scale 1000 --set aer.sensor_backlog=1048576"
                " --set aer.dvs_fifo_depth=20 --timeline " + tl.string() + " --vcd " + vcd.string() +
                " --vcd-signals '*.level' --vcd-signals 'top.davis_controller.dvs_state_machine.*' --trace-from-us 1200 --trace-to-us 1300"),
            0);
  const json j = check_timeline(tl, 1200, 1300);  // a rotation at 1254 us, drops from 1248 us
  std::set<std::string> instants;
  for (const auto& e : j["traceEvents"])
    if (e["ph"] == "i") instants.insert(e["name"].get<std::string>());
  EXPECT_TRUE(instants.count("rotation"));
  EXPECT_TRUE(instants.count("dvs_fifo_full"));
  for (auto& [id, v] : check_vcd(vcd))
    EXPECT_TRUE(v.first.ends_with(".level") || v.first.rfind("top.davis_controller.dvs_state_machine.", 0) == 0) << v.first;
  fs::remove(tl);
  fs::remove(vcd);
}

// The console's k at 200 ms: each config write is issued on its register's
// track, accepted there, first used on the reading PE's track, and a flow
// joins issue to use.
TEST(Traces, RegisterWriteIssuedAcceptedFirstUsed) {
  const auto tl = tmp("k.json"), script = tmp("k.txt");
  std::ofstream(script) << "at 200 ms set k 1000\n";
  ASSERT_EQ(run("--input " + kDemo + " --to 201000 --script " + script.string() + " --timeline " + tl.string() +
                " --trace-from-us 200500 --trace-to-us 200600"),
            0);
  const json j = check_timeline(tl, 200500, 200600);
  std::map<int, std::string> tracks;
  std::multiset<std::string> at;  // "what@track"
  std::map<uint64_t, std::pair<std::string, std::string>> flows;  // id -> start, end tracks
  for (const auto& e : j["traceEvents"]) {
    if (e["ph"] == "M" && e["name"] == "thread_name") tracks[e["tid"].get<int>()] = e["args"]["name"];
    if (e["ph"] == "i") at.insert(e["name"].get<std::string>() + "@" + tracks[e["tid"].get<int>()]);
    if (e["ph"] == "s") flows[e["id"].get<uint64_t>()].first = tracks[e["tid"].get<int>()];
    if (e["ph"] == "f") flows[e["id"].get<uint64_t>()].second = tracks[e["tid"].get<int>()];
  }
  for (const char* reg : {"abmof.config", "sfast.config"}) {
    EXPECT_EQ(at.count(std::string("register_issued@") + reg), 1u) << reg;
    EXPECT_EQ(at.count(std::string("register_write@") + reg), 1u) << reg;
  }
  EXPECT_EQ(at.count("register_first_used@top.edflow.abmof.dvs_interface"), 1u);
  EXPECT_EQ(at.count("register_first_used@top.edflow.sfast.pre_process_stream"), 1u);
  std::set<std::pair<std::string, std::string>> arrows;
  for (auto& [id, ends] : flows) arrows.insert(ends);
  EXPECT_EQ(flows.size(), 2u);
  EXPECT_TRUE(arrows.count({"abmof.config", "top.edflow.abmof.dvs_interface"}));
  EXPECT_TRUE(arrows.count({"sfast.config", "top.edflow.sfast.pre_process_stream"}));
  fs::remove(tl);
  fs::remove(script);
}

TEST(Traces, BoundedBySizeAndSaysSo) {
  const auto tl = tmp("b.json");
  ASSERT_EQ(run("--input " + kDemo + " --to 50000 --timeline " + tl.string() + " --trace-max-records 5000"), 0);
  const json j = check_timeline(tl, 0, 1e12);
  size_t events = 0;
  for (const auto& e : j["traceEvents"]) events += e["ph"] != "M";
  EXPECT_EQ(events, 5000u);
  EXPECT_EQ(j["otherData"]["truncated"], true);
  EXPECT_LT(fs::file_size(tl), 5000u * 300);
  fs::remove(tl);
}

TEST(Traces, CompleteAfterCtrlCAndAfterAnInputError) {
  const auto tl = tmp("c.json"), vcd = tmp("c.vcd");
  edflow::test::SpawnOptions ctrl_c;
  ctrl_c.send_signal = SIGINT;
  ctrl_c.signal_after_s = 1.5;
  // A long generated stream: the interrupt comes well before its end.
  const auto s = edflow::test::spawn_edflow({"run", "--quiet", "--generate", "random:rate_meps=1,events=30000000",
                                             "--timeline", tl.string(), "--vcd", vcd.string(), "--trace-to-us",
                                             "3000"},
                                            ctrl_c);
  ASSERT_TRUE(s.exited);
  EXPECT_EQ(s.exit_code, 130);  // interrupted, its traces written
  check_timeline(tl, 0, 3000);
  check_vcd(vcd);
  // A recording cut in the middle: the reader fails, the run reports an input error.
  const auto cut = tmp("cut.aedat4");
  fs::copy_file(kSample, cut);
  fs::resize_file(cut, fs::file_size(kSample) * 2 / 3);
  EXPECT_NE(run("--input " + cut.string() + " --timeline " + tl.string()), 0);
  check_timeline(tl, 0, 1e12);
  for (auto& p : {tl, vcd, cut}) fs::remove(p);
}

// edflow-vp render: a PNG per slice from a run's rows; a file that is not
// one a clear error.
TEST(Render, APngPerSliceAndClearErrors) {
  const auto rows = tmp("rows.csv"), out = tmp("frames"), bad = tmp("bad.csv");
  ASSERT_EQ(run("--input " + kSample + " --rows " + rows.string()), 0);
  const std::string render = "render --input " + kSample + " --out " + out.string() + " --rows ";
  const auto frames = edflow::test::run_tool(render + rows.string());
  ASSERT_EQ(frames.code, 0) << frames.text;
  size_t pngs = 0;
  for (auto& e : fs::directory_iterator(out)) {
    const std::string head = text_of(e.path()).substr(0, 8);
    pngs += head == "\x89PNG\r\n\x1a\n";
  }
  EXPECT_EQ(pngs, 3u);  // the sample's 2 rotations: 3 slices
  std::ofstream(bad) << "t,x,y,p\n1,2,3,4\n";
  const auto refused = edflow::test::run_tool(render + bad.string());
  EXPECT_NE(refused.code, 0);
  EXPECT_NE(refused.text.find("not a --rows file"), std::string::npos) << refused.text;
  fs::remove_all(out);
  for (auto& p : {rows, bad}) fs::remove(p);
}
