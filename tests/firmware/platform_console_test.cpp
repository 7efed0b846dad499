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

const json& console_k() {
  static const json j = run("console_k", "at 200 ms set k 1000\n");
  return j;
}

TEST(PlatformConsole, AreaThresholdChangesRotationsFromItsTime) {
  const json& j = console_k();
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

// The k write's three times (report output.register_writes): the firmware
// issues ABMOF's config write once the last of "j1000\r" (6 bytes of 10
// bits at 115200 baud) has arrived, the slave accepts it one PS-to-PL
// access later (150 ns + 2 interconnect + 2 slave cycles at 100 MHz), and
// DVSInterface first uses it for the next event it takes; SFAST's follows.
TEST(PlatformConsole, AreaThresholdWriteIssuedAcceptedFirstUsed) {
  const json& j = console_k();
  ASSERT_TRUE(j["ok"].get<bool>());
  const json& writes = j["report"]["output"]["register_writes"];
  ASSERT_EQ(writes.size(), 2u) << writes.dump(1);
  const json& a = writes[0];
  const json& s = writes[1];
  EXPECT_EQ(a["register"], "abmof.config");
  EXPECT_EQ(a["value"], (1000u << 8) | 1u);
  EXPECT_EQ(s["register"], "sfast.config");
  const double last_byte_us = kChangeUs + 6 * 10 / 115200.0 * 1e6;
  EXPECT_GE(a["issued_us"].get<double>(), last_byte_us);
  EXPECT_LT(a["issued_us"].get<double>(), last_byte_us + 20);
  EXPECT_NEAR(a["accepted_us"].get<double>() - a["issued_us"].get<double>(), 0.19, 1e-6);
  EXPECT_GT(s["issued_us"].get<double>(), a["accepted_us"].get<double>());
  for (const json* w : {&a, &s}) {
    ASSERT_TRUE((*w)["first_used_us"].is_number()) << (*w).dump();
    EXPECT_GT((*w)["first_used_us"].get<double>(), (*w)["accepted_us"].get<double>());
    EXPECT_LT((*w)["first_used_us"].get<double>(), (*w)["accepted_us"].get<double>() + 50);
    const auto t = test::event_times(kInput);
    const auto e = (*w)["event"].get<size_t>();
    ASSERT_LT(e, t.size());
    EXPECT_LE(t[e], (*w)["first_used_us"].get<double>()) << "the event is sensed before it is processed";
  }
  EXPECT_EQ(a["pe"], "top.edflow.abmof.dvs_interface");
  EXPECT_EQ(s["pe"], "top.edflow.sfast.pre_process_stream");
}
