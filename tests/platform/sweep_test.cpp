// edflow-vp sweep: one run per combination of the --vary lists, compared in
// one table; the figures come from each run's own report.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "tests/support/run_tool.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kSample = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-sample.aedat4";

using Out = edflow::test::ToolOutput;
Out sh(const std::string& args) { return edflow::test::run_tool("sweep -q " + args); }

}  // namespace

TEST(Sweep, EveryCombinationRunsAndItsFiguresComeFromItsReport) {
  const fs::path j = fs::temp_directory_path() / ("edflow_sweep_" + std::to_string(::getpid()) + ".json");
  const Out o = sh("-j 2 --power --vary match.npc[0]=3,2 --vary edflow.fifo.abmof_input=70,35 --json " +
                   j.string() + " --input " + kSample);
  ASSERT_EQ(o.code, 0) << o.text;
  std::ifstream in(j);
  const json all = json::parse(in);
  ASSERT_EQ(all.size(), 4u);  // 2 x 2, the first axis slowest
  EXPECT_EQ(all[0]["set"], json({"match.npc[0]=3", "edflow.fifo.abmof_input=70"}));
  EXPECT_EQ(all[3]["set"], json({"match.npc[0]=2", "edflow.fifo.abmof_input=35"}));
  const json& base = all[0]["figures"];
  EXPECT_EQ(base["status"], "completed");
  EXPECT_EQ(base["events_in"], 6676);
  EXPECT_EQ(base["corners"], 1050);  // the golden sample's corners
  EXPECT_GT(base["flow_vectors"].get<double>(), 0);
  for (const auto& c : all) {
    EXPECT_EQ(c["exit_code"], 0);
    EXPECT_EQ(c["figures"]["flow_vectors"], base["flow_vectors"]) << c["set"];  // same function
  }
  // NPC 2 at scale 0: fewer SAD accumulators (DSP), the same BRAM, slower matching.
  const json& npc2 = all[2]["figures"];
  EXPECT_LT(npc2["dsp48"].get<double>(), base["dsp48"].get<double>());
  EXPECT_EQ(npc2["bram18k"], base["bram18k"]);
  EXPECT_GE(npc2["latency_p99_us"].get<double>(), base["latency_p99_us"].get<double>());
  EXPECT_NE(o.text.find("match.npc[0]=2 edflow.fifo.abmof_input=35"), std::string::npos) << o.text;
  fs::remove(j);
}

// A whole per-scale array as one axis: its values separated by ';'.
TEST(Sweep, AnAxisVariesAWholeArray) {
  const fs::path j = fs::temp_directory_path() / ("edflow_sweep_array_" + std::to_string(::getpid()) + ".json");
  const Out o = sh("--power --vary 'match.npc=3,1,1;3,3,3' --json " + j.string() + " --input " + kSample);
  ASSERT_EQ(o.code, 0) << o.text;
  std::ifstream in(j);
  const json all = json::parse(in);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[1]["set"], json({"match.npc=3,3,3"}));
  EXPECT_GT(all[1]["figures"]["dsp48"].get<double>(), all[0]["figures"]["dsp48"].get<double>());
  fs::remove(j);
  EXPECT_NE(sh("--vary 'match.npc=3,1' --input " + kSample).code, 0);  // an array holds 3
}

TEST(Sweep, BadAxesAndFailingConfigurationsAreNamed) {
  Out o = sh("--vary no.such.param=1 --input " + kSample);
  EXPECT_NE(o.code, 0);
  EXPECT_NE(o.text.find("no parameter 'no.such.param'"), std::string::npos) << o.text;
  o = sh("--vary 'match.npc[3]=1' --input " + kSample);
  EXPECT_NE(o.code, 0);
  EXPECT_NE(o.text.find("no parameter 'match.npc[3]'"), std::string::npos) << o.text;
  o = sh("--vary match.npc[0] --input " + kSample);
  EXPECT_NE(o.code, 0);
  EXPECT_NE(o.text.find("expected NAME=V1,V2"), std::string::npos) << o.text;
  o = sh("--vary match.npc[0]=3");
  EXPECT_NE(o.code, 0);
  EXPECT_NE(o.text.find("give --input FILE or --generate"), std::string::npos) << o.text;
  // One configuration out of range: its row says failed with the run's own
  // message, the others still run, and the exit code says not all passed.
  o = sh("--vary edflow.fifo.abmof_event=0,30 --input " + kSample);
  EXPECT_EQ(o.code, 1);
  EXPECT_NE(o.text.find("edflow.fifo.abmof_event = 0 is outside"), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("completed"), std::string::npos) << o.text;
}
