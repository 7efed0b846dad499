// memory.slices 3 against 4 (thesis §6.4.1): without the spare slice the
// slice t takes at a rotation is cleared then, and the rotating event
// waits the whole clear at every rotation and scale; the slices hold what
// they hold with the spare (the rows are the same as with the background
// clear of a spare), the timing and the BRAM are not. Values the
// simulation does not follow are refused naming the parameter.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kTool = std::string(EDFLOW_BINARY_DIR) + "/edflow-vp";
const std::string kDemo = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-emlb-demo01.aedat4";

fs::path tmp(const std::string& name) {
  return fs::temp_directory_path() / ("edflow_slices_" + std::to_string(::getpid()) + "_" + name);
}

std::string text_of(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

struct Outcome {
  int code = -1;
  json report;
  std::string rows, err;
};

Outcome run(const std::string& name, const std::string& sets) {
  const auto r = tmp(name + ".json"), rows = tmp(name + ".rows"), err = tmp(name + ".err");
  Outcome out;
  out.code = std::system((kTool + " run --quiet --power -i " + kDemo + " --to 60000 -r " + r.string() +
                          " --rows " + rows.string() + " --set abmof.slice_clear=background " + sets + " 2> " +
                          err.string())
                             .c_str());
  if (fs::exists(r)) out.report = json::parse(text_of(r));
  out.rows = text_of(rows);
  out.err = text_of(err);
  for (auto& p : {r, rows, err}) fs::remove(p);
  return out;
}

uint64_t stat(const json& report, const std::string& pe, const char* name) {
  const json& s = report["stats"][pe];
  return s.contains(name) ? s[name]["value"].get<uint64_t>() : 0;
}

}  // namespace

TEST(SliceCount, ThreeSlicesWaitForTheClearAtEveryRotation) {
  const Outcome four = run("four", "");
  const Outcome three = run("three", "--set memory.slices=3");
  ASSERT_EQ(four.code, 0) << four.err;
  ASSERT_EQ(three.code, 0) << three.err;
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
  const auto res = tmp("res.json");
  ASSERT_EQ(std::system((kTool + " resources --json --set memory.slices=3 --set abmof.slice_clear=background > " +
                         res.string()).c_str()),
            0);
  EXPECT_EQ(json::parse(text_of(res))["resources"], three.report["power"]["resources"]);
  fs::remove(res);
}

TEST(SliceCount, UnsimulatedCountsAreRefused) {
  const Outcome five = run("five", "--set memory.slices=5");
  EXPECT_NE(five.code, 0);
  EXPECT_NE(five.err.find("memory.slices = 5"), std::string::npos) << five.err;
  const Outcome incremental = run("inc", "--set memory.slices=3 --set abmof.slice_clear=incremental");
  EXPECT_NE(incremental.code, 0);
  EXPECT_NE(incremental.err.find("abmof.slice_clear=background"), std::string::npos) << incremental.err;
}
