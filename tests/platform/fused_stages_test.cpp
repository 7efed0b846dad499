// kernel fuse_stages (models/pe/stage_chain.h): the EDFLOW stage chains on
// one thread each give the whole report and every per-event row of one
// thread per PE: on demo01, a dense synthetic stream, without temporal
// decoupling, in the thesis variant, with EFAST, and with the firmware
// changing thresholds mid-run.
#include <gtest/gtest.h>

#include "platforms/davis346zynq/run_platform.h"
#include "tests/firmware/camera_run.h"

using namespace edflow;
using nlohmann::json;

namespace {

const std::string kDemo = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-emlb-demo01.aedat4";

struct Scenario {
  std::string name;
  std::function<void(davis::RunRequest&, const std::string& stem)> setup;
};

// The report without what differs between any two runs (wall time, date)
// and the switch itself.
json comparable(json report) {
  report.erase("run");
  report.erase("created");
  report["config"].erase("fuse_stages");
  return report;
}

void expect_same_both_ways(const Scenario& s) {
  json runs[2];
  for (int fuse = 0; fuse < 2; ++fuse)
    runs[fuse] = test::run_camera(s.name + (fuse ? "_fused" : "_threads"),
                                  [&](davis::RunRequest& req, const std::string& stem) {
                                    s.setup(req, stem);
                                    req.assignments.push_back(fuse ? "fuse_stages=true" : "fuse_stages=false");
                                  });
  const json &threads = runs[0], &fused = runs[1];
  ASSERT_TRUE(threads["ok"].get<bool>()) << s.name << ": " << threads["error"];
  ASSERT_TRUE(fused["ok"].get<bool>()) << s.name << ": " << fused["error"];
  EXPECT_EQ(fused["report"]["config"]["fuse_stages"]["value"], true);
  EXPECT_EQ(threads["report"]["config"]["fuse_stages"]["value"], false);
  ASSERT_GT(threads["rows"].size(), 1000u) << s.name;
  EXPECT_TRUE(fused["rows"] == threads["rows"]) << s.name << ": per-event rows differ";
  const json patch = json::diff(comparable(threads["report"]), comparable(fused["report"]));
  EXPECT_TRUE(patch.empty()) << s.name << ": " << patch.dump().substr(0, 2000);
}

}  // namespace

TEST(FusedStages, Demo01) {
  expect_same_both_ways({"fused_demo01", [](davis::RunRequest& r, const std::string&) { r.input = kDemo; }});
}

TEST(FusedStages, DenseSyntheticStream) {
  expect_same_both_ways({"fused_dense", [](davis::RunRequest& r, const std::string&) {
                           r.generate = "random:rate_meps=2,events=40000,seed=5";
                           r.assignments = {"match.dense=true"};
                         }});
}

TEST(FusedStages, WithoutTemporalDecoupling) {
  expect_same_both_ways({"fused_q0", [](davis::RunRequest& r, const std::string&) {
                           r.input = kDemo;
                           r.assignments = {"quantum_us=0"};
                         }});
}

TEST(FusedStages, ThesisVariant) {
  expect_same_both_ways({"fused_thesis", [](davis::RunRequest& r, const std::string&) {
                           r.input = kDemo;
                           r.variant = "thesis";
                         }});
}

TEST(FusedStages, Efast) {
  expect_same_both_ways({"fused_efast", [](davis::RunRequest& r, const std::string&) {
                           r.input = kDemo;
                           r.assignments = {"edflow.corner_detector=efast"};
                         }});
}

TEST(FusedStages, FirmwareChangesThresholdsMidRun) {
  expect_same_both_ways({"fused_console", [](davis::RunRequest& r, const std::string& stem) {
                           r.input = kDemo;
                           test::write_file(r.console_script = stem + ".script",
                                            "at 200 ms set k 1000\nat 300 ms toggle abmof_mode\n"
                                            "at 350 ms set sfast_threshold 7\n");
                         }});
}
