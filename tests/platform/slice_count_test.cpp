// memory.slices 3 against 4 (thesis §6.4.1): without the spare slice the
// slice t takes at a rotation is cleared then, and the rotating event
// waits the whole clear at every rotation and scale; the slices hold what
// they hold with the spare (the rows are the same as with the background
// clear of a spare), the timing and the BRAM are not. Values the
// simulation does not follow are refused naming the parameter.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/run_tool.h"

using nlohmann::json;

namespace {

const std::string kDemo = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-emlb-demo01.aedat4";

using Outcome = edflow::test::RunOutputs;

// demo01's first 60 ms with the background clear and the given --set options.
Outcome run(const std::string& sets) {
  return edflow::test::run_outputs("--power -i " + kDemo + " --to 60000 --set abmof.slice_clear=background " + sets);
}

uint64_t stat(const json& report, const std::string& pe, const char* name) {
  const json& s = report["stats"][pe];
  return s.contains(name) ? s[name]["value"].get<uint64_t>() : 0;
}

}  // namespace

TEST(SliceCount, ThreeSlicesWaitForTheClearAtEveryRotation) {
  const Outcome four = run("");
  const Outcome three = run("--set memory.slices=3");
  ASSERT_EQ(four.code, 0) << four.text;
  ASSERT_EQ(three.code, 0) << three.text;
  ASSERT_GT(four.rows.size(), 1000u);
  EXPECT_TRUE(four.rows == three.rows) << "the slices t-1 and t-2 are the same with or without a spare";
  const uint64_t rotations = stat(three.report, "top.edflow.abmof.slice_rotator", "rotations");
  ASSERT_GE(rotations, 2u);
  // The whole slice through both write ports at every rotation: 4096
  // cycles at the fine scale as built (§6.4.1: "about 4086", 41 us), a
  // quarter per coarser scale (subsampled by 2 each way).
  for (int s = 0; s < 3; ++s) {
    const std::string pe = "top.edflow.abmof.s" + std::to_string(s) + ".rw_slices";
    EXPECT_EQ(stat(four.report, pe, "rotation_stall_cycles"), 0u) << pe;
    EXPECT_EQ(stat(three.report, pe, "rotation_stall_cycles"), rotations * (4096u >> (2 * s))) << pe;
  }
  EXPECT_GT(three.report["output"]["host"]["latency_us"]["max"].get<double>(),
            four.report["output"]["host"]["latency_us"]["max"].get<double>());
  const double bram3 = three.report["power"]["resources_total"]["bram18k"].get<double>();
  const double bram4 = four.report["power"]["resources_total"]["bram18k"].get<double>();
  EXPECT_LT(bram3, bram4) << "one slice less per scale";
  // The estimate alone prices the same design.
  const auto res = edflow::test::run_tool("resources --json --set memory.slices=3 --set abmof.slice_clear=background");
  ASSERT_EQ(res.code, 0) << res.text;
  EXPECT_EQ(json::parse(res.text)["resources"], three.report["power"]["resources"]);
}

TEST(SliceCount, UnsimulatedCountsAreRefused) {
  const Outcome five = run("--set memory.slices=5");
  EXPECT_NE(five.code, 0);
  EXPECT_NE(five.text.find("memory.slices = 5"), std::string::npos) << five.text;
  const Outcome incremental = run("--set memory.slices=3 --set abmof.slice_clear=incremental");
  EXPECT_NE(incremental.code, 0);
  EXPECT_NE(incremental.text.find("abmof.slice_clear=background"), std::string::npos) << incremental.text;
}
