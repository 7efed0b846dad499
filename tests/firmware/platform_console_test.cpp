// End to end: the whole virtual camera (sensor, DAVIS controller, SFAST,
// ABMOF, USB) with the console firmware on the PS, driven by a script.
// Each console change (SFAST threshold, k, corners-only mode) must leave
// every event before its simulated time as in a run without the change,
// and change the hardware's output after it.
#include <gtest/gtest.h>


#include "platforms/davis346zynq/run_platform.h"
#include "tests/firmware/camera_run.h"

using namespace edflow;
using nlohmann::json;

namespace {

const std::string kInput = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-emlb-demo01.aedat4";
constexpr int64_t kChangeUs = 200'000;  // the script's time

// Runs the camera (with a script if given) and returns the report and rows.
json run(const std::string& name, const std::string& script) {
  return test::run_camera(name, [&](davis::RunRequest& req, const std::string& stem) {
    req.input = kInput;
    if (!script.empty()) test::write_file(req.console_script = stem + ".script", script);
  });
}

const json& baseline() {
  static const json b = run("console_baseline", "");
  return b;
}

// The first row (after the header) that differs, and how many differ.
std::pair<size_t, size_t> compare(const json& a, const json& b, bool same_count) {
  size_t first = SIZE_MAX, n = 0;
  const auto& ra = a["rows"];
  const auto& rb = b["rows"];
  if (same_count) {
    EXPECT_EQ(ra.size(), rb.size());
  }
  for (size_t i = 1; i < std::min(ra.size(), rb.size()); ++i)
    if (ra[i] != rb[i]) {
      if (first == SIZE_MAX) first = i - 1;
      ++n;
    }
  return {first, n};
}

// Rows are one per event leaving the IPs, in order: 1:1 with the input
// events up to the first difference (unless events are filtered out).
void expect_changes_from_script_time(const json& changed, const char* what, bool same_count = true) {
  ASSERT_TRUE(baseline()["ok"].get<bool>());
  ASSERT_TRUE(changed["ok"].get<bool>());
  const auto [first, n] = compare(baseline(), changed, same_count);
  ASSERT_NE(first, SIZE_MAX) << what << ": the change had no effect on the hardware";
  const auto t = test::event_times(kInput);
  ASSERT_LT(first, t.size());
  // Events reach SFAST a few us after the sensor: allow 1 ms of pipeline.
  EXPECT_GE(t[first], kChangeUs - 1000) << what << ": output changed before the console command";
  EXPECT_GT(n, 10u) << what;
}

}  // namespace

TEST(PlatformConsole, SfastThresholdChangesCornersFromItsTime) {
  const json j = run("console_threshold", "at 200 ms set sfast_threshold 7\n");
  expect_changes_from_script_time(j, "SFAST threshold 7");
  EXPECT_EQ(j["report"]["output"]["registers"]["sfast"]["threshold"], 7);
  EXPECT_EQ(baseline()["report"]["output"]["registers"]["sfast"]["threshold"], 3);
}

TEST(PlatformConsole, AreaThresholdChangesRotationsFromItsTime) {
  const json j = run("console_k", "at 200 ms set k 1000\n");
  expect_changes_from_script_time(j, "k 1000");
  EXPECT_EQ(j["report"]["output"]["registers"]["abmof"]["area_threshold"], 1000);
  EXPECT_EQ(j["report"]["output"]["registers"]["sfast"]["area_threshold"], 1000);
}

TEST(PlatformConsole, CornersOnlyModeFromItsTime) {
  const json j = run("console_corners_only", "at 200 ms toggle sfast_output\n");
  // Only corners leave SFAST from then on: fewer events reach the output.
  expect_changes_from_script_time(j, "corners only", false);
  EXPECT_LT(j["rows"].size(), baseline()["rows"].size());
}

TEST(PlatformConsole, WithoutScriptNoPsSection) {
  EXPECT_FALSE(baseline()["report"]["output"].contains("ps"))
      << "a run without console or script builds no PS";
}
