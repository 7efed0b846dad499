// edflow-vp run --power end to end: a quiet and a busy stretch of the same
// real recording differ only in the activity-proportional part, and the
// report holds the power and resource sections.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/run_tool.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json run(const std::string& args) { return edflow::test::run_edflow("--power " + args); }

const std::string kRecording = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-emlb-demo01.aedat4";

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
