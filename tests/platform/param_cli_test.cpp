// The parameter tree through the command line, as a user meets it: every
// command takes the same names with the same parser (issue 19), a value
// is checked before it is narrowed and NaN is refused (issue 18), and
// `resources --set X` prices the same hardware as `run --power --set X` for
// every parameter declared to change the estimate. EDFLOW_VP overrides the
// binary (to show a build from before the tree fails these).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include "tests/support/run_tool.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kSample = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-sample.aedat4";
const std::string kGen = "--generate random:rate_meps=1,events=400";

struct Shell {
  int code;
  std::string out;  // stdout and stderr
};

// `edflow-vp ARGS` ($EDFLOW_VP if set): its exit code and what it printed.
Shell shell(const std::string& args) {
  const edflow::test::ToolOutput o = edflow::test::run_tool(args);
  return {o.code, o.text};
}

fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / ("edflow_param_cli_" + std::to_string(::getpid()) + "_" + name);
}

json run_report(const std::string& args) {
  const fs::path r = temp("report.json");
  const Shell s = shell("run --quiet --report " + r.string() + " " + args);
  EXPECT_EQ(s.code, 0) << args << "\n" << s.out;
  std::ifstream f(r);
  json j = json::parse(f, nullptr, false);
  fs::remove(r);
  return j;
}

TEST(ParamCli, AValueBeyondTheTypeIsRefusedNotWrapped) {
  // 2^32 + 1024 ran as 1024 when it was cast before its range check.
  const Shell s = shell("run --quiet " + kGen + " --set edflow.fifo.ip_input=4294968320");
  EXPECT_NE(s.code, 0) << s.out;
  EXPECT_NE(s.out.find("edflow.fifo.ip_input"), std::string::npos) << s.out;
}

TEST(ParamCli, NanIsRefusedFromTheCommandLineAndFromToml) {
  const Shell s = shell("run --quiet " + kGen + " --set usb.bandwidth_mbyte_s=nan");
  EXPECT_NE(s.code, 0) << s.out;
  EXPECT_NE(s.out.find("usb.bandwidth_mbyte_s"), std::string::npos) << s.out;
  const fs::path f = temp("nan.toml");
  std::ofstream(f) << "[usb]\nbandwidth_mbyte_s = nan\n";
  const Shell t = shell("run --quiet " + kGen + " -c " + f.string());
  EXPECT_NE(t.code, 0) << t.out;
  EXPECT_NE(t.out.find(f.string() + ":2"), std::string::npos) << t.out;
  fs::remove(f);
}

TEST(ParamCli, EveryCommandTakesTheRunNamesWithTheSameParser) {
  // resources had its own names; golden took only SFAST/ABMOF's; accuracy
  // read no hex and no on/off.
  EXPECT_EQ(shell("resources --set 'match.npc[1]=2'").code, 0);
  EXPECT_EQ(shell("golden --input " + kSample + " --set usb.fifo_depth=0x4000 --set fuse_stages=off").code, 0);
  const Shell a = shell("accuracy --input " + kSample + " --set rotation.area_threshold=0x2BC --set match.dense=on");
  EXPECT_EQ(a.code, 0) << a.out;
  const Shell old = shell("resources --set resources.npc_medium=2");
  EXPECT_NE(old.code, 0) << "the resources-only names are gone";
  // A rule the simulated blocks enforce is the tree's: resources priced an
  // even block side that run refused.
  const Shell even = shell("resources --set 'match.block[2]=14'");
  EXPECT_NE(even.code, 0) << even.out;
  EXPECT_NE(even.out.find("match.block[2]"), std::string::npos) << even.out;
}

// Per-scale values are one array parameter: the whole array as 3,1,1 on
// the command line and [3, 1, 1] in TOML, or one element as name[i].
TEST(ParamCli, PerScaleValuesAreArraysWithOneSyntax) {
  const json whole = json::parse(shell("params --json --set match.npc=2,3,1").out);
  EXPECT_EQ(whole["match.npc"]["value"], json({2, 3, 1}));
  EXPECT_EQ(whole["match.npc"]["default"], json({3, 1, 1}));
  const json element = json::parse(shell("params --json --set 'match.npc[1]=3' --set 'match.npc[0]=2'").out);
  EXPECT_EQ(element["match.npc"]["value"], json({2, 3, 1}));
  const fs::path f = temp("array.toml");
  std::ofstream(f) << "match.npc = [2, 3, 1]\n[abmof.timing]\nrw_overhead = [1, 2, 3]\n";
  const json toml = json::parse(shell("params --json -c " + f.string()).out);
  EXPECT_EQ(toml["match.npc"]["value"], json({2, 3, 1}));
  EXPECT_EQ(toml["abmof.timing.rw_overhead"]["value"], json({1, 2, 3}));
  EXPECT_EQ(toml["match.npc"]["origin"], f.string() + ":1");
  fs::remove(f);
  for (const char* bad : {"match.npc=2,1", "match.npc=2,1,1,1", "'match.npc=[2,1,1]'", "'match.npc[3]=2'",
                          "'match.npc[1]=0'", "'usb.fifo_depth[0]=2'", "'match.npc[x]=2'"}) {
    const Shell s = shell(std::string("resources --set ") + bad);
    EXPECT_NE(s.code, 0) << bad << "\n" << s.out;
    EXPECT_NE(s.out.find("parameter"), std::string::npos) << bad << "\n" << s.out;
  }
}

// The scalar names of the triplets are refused, naming the element that
// replaced each (no silent alias).
TEST(ParamCli, TheOldPerScaleNamesAreRefusedNamingTheNewOne) {
  const std::pair<const char*, const char*> renamed[] = {
      {"match.npc_fine", "match.npc[0]"}, {"abmof.timing.npc_medium", "match.npc[1]"},
      {"abmof.timing.npc_coarse", "match.npc[2]"}, {"match.block_medium", "match.block[1]"},
      {"abmof.timing.rw_overhead_coarse", "abmof.timing.rw_overhead[2]"},
      {"abmof.timing.reorder_overhead_medium", "abmof.timing.reorder_overhead[1]"},
      {"abmof.timing.colsad_overhead_fine", "abmof.timing.colsad_overhead[0]"},
      {"abmof.timing.rowsum_overhead_medium", "abmof.timing.rowsum_overhead[1]"}};
  for (const auto& [old_name, new_name] : renamed) {
    const Shell s = shell(std::string("resources --set ") + old_name + "=3");
    EXPECT_NE(s.code, 0) << old_name;
    EXPECT_NE(s.out.find(std::string("is now ") + new_name), std::string::npos) << s.out;
  }
  const fs::path f = temp("old.toml");
  std::ofstream(f) << "[match]\nnpc_fine = 2\n";
  const Shell t = shell("run --quiet " + kGen + " -c " + f.string());
  EXPECT_NE(t.code, 0);
  EXPECT_NE(t.out.find(f.string() + ":2"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("match.npc[0]"), std::string::npos) << t.out;
  fs::remove(f);
}

TEST(ParamCli, NpcAtEveryScaleReachesTheRunsPowerEstimate) {
  const json one = run_report(kGen + " --power");
  const json three = run_report(kGen + " --power --set 'match.npc[1]=3'");
  ASSERT_TRUE(one.contains("power") && three.contains("power"));
  EXPECT_GT(three["power"]["resources"]["abmof"]["dsp"].get<int>(), one["power"]["resources"]["abmof"]["dsp"].get<int>());
  EXPECT_EQ(three["config"]["match.npc"]["origin"], "--set");
  EXPECT_EQ(three["config"]["match.npc"]["value"], json({3, 3, 1}));
}

TEST(ParamCli, TheTomlOfParamsReadsBack) {
  const std::string sets = " --variant thesis --set usb.bandwidth_mbyte_s=12.5 --set memory.ports=single";
  const Shell toml = shell("params --toml" + sets);
  ASSERT_EQ(toml.code, 0) << toml.out;
  EXPECT_NE(toml.out.find("\nmatch.npc = [2, 1, 1]\n"), std::string::npos) << "arrays print as TOML arrays";
  const fs::path f = temp("tree.toml");
  std::ofstream(f) << toml.out;
  const Shell direct = shell("params --json" + sets);
  const Shell back = shell("params --json -c " + f.string());
  ASSERT_EQ(back.code, 0) << back.out;
  const json a = json::parse(direct.out), b = json::parse(back.out);
  ASSERT_EQ(a.size(), b.size());
  for (auto& [name, e] : a.items()) EXPECT_EQ(e["value"], b[name]["value"]) << name;
  fs::remove(f);
}

// A second value for a parameter: two steps (an odd block stays odd),
// twice, or one step, within its range.
std::string second_value(const json& p) {
  const json d = p["default"], lo = p["range"][0], hi = p["range"][1];
  if (d.is_boolean()) return d.get<bool>() ? "false" : "true";
  if (d.is_string()) return (hi != d ? hi : lo).get<std::string>();
  const double v = d.get<double>();
  for (double c : {v + 2, v * 2, v - 2, v + 1, v - 1})
    if (c >= lo.get<double>() && c <= hi.get<double>() && c != v)
      return d.is_number_integer() ? std::to_string(static_cast<long long>(c)) : json(c).dump();
  return d.dump();
}

TEST(ParamCli, ResourcesAndRunPowerAgreeForEveryPricedParameter) {
  const Shell list = shell("params --json");
  ASSERT_EQ(list.code, 0) << list.out;
  int checked = 0;
  const json params = json::parse(list.out);
  std::vector<std::string> sets;  // each scalar, and each element of an array (name[i])
  for (auto& [name, p] : params.items()) {
    if (p["hardware"] != "estimated") continue;  // estimate_only ones: run refuses them
    if (name == "edflow.corner_detector") continue;
    // Simulated at 3 (with the background clear) and 4 only, 5-8 priced
    // only: tests/platform/slice_count_test.cpp checks 3 both ways.
    if (name == "memory.slices") continue;
    if (!p["default"].is_array()) sets.push_back(" --set " + name + "=" + second_value(p));
    for (size_t i = 0; p["default"].is_array() && i < p["default"].size(); ++i) {
      json element = p;
      element["default"] = p["default"][i];
      sets.push_back(" --set '" + name + "[" + std::to_string(i) + "]=" + second_value(element) + "'");
    }
  }
  EXPECT_NE(std::find(sets.begin(), sets.end(), " --set 'match.npc[2]=3'"), sets.end());
  for (const std::string& set : sets) {
    const Shell res = shell("resources --json" + set);
    const fs::path r = temp("agree.json");
    const Shell run = shell("run --quiet --power --report " + r.string() + " " + kGen + set);
    // A value a rule across parameters refuses is refused by both alike.
    EXPECT_EQ(res.code == 0, run.code == 0) << set << "\n" << res.out << "\n" << run.out;
    if (res.code == 0 && run.code == 0) {
      std::ifstream f(r);
      const json report = json::parse(f);
      EXPECT_EQ(json::parse(res.out)["resources"], report["power"]["resources"]) << set;
      ++checked;
    }
    fs::remove(r);
  }
  EXPECT_GT(checked, 20);
}

}  // namespace
