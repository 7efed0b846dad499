// End to end: the whole virtual camera (sensor, DAVIS controller, SFAST,
// ABMOF, USB) with the console firmware on the PS, driven by a script.
// Each console change (SFAST threshold, k, corners-only mode) must leave
// every event before its simulated time as in a run without the change,
// and change the hardware's output after it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <sstream>

#include "common/event.h"
#include "io/event_stream.h"
#include "platforms/davis346zynq/run_platform.h"
#include "tests/support/isolated.h"

using namespace edflow;
using nlohmann::json;

namespace {

const std::string kInput = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-emlb-demo01.aedat4";
constexpr int64_t kChangeUs = 200'000;  // the script's time

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

// Runs the camera (with a script if given) and returns the report and rows.
json run(const std::string& name, const std::string& script) {
  auto r = test::run_isolated([&] {
    davis::RunRequest req;
    req.input = kInput;
    req.progress = false;
    // ctest runs each test in its own process and every process computes
    // the baseline: the pid keeps their files apart.
    const std::string stem = std::string(EDFLOW_BINARY_DIR) + "/" + name + "_" + std::to_string(::getpid());
    req.rows_output = stem + ".rows.csv";
    if (!script.empty()) {
      req.console_script = stem + ".script";
      std::ofstream(req.console_script) << script;
    }
    auto res = davis::run_platform(req);
    json out{{"ok", res.ok}, {"report", res.report}, {"rows", lines_of(req.rows_output)}};
    std::filesystem::remove(req.rows_output);
    if (!script.empty()) std::filesystem::remove(req.console_script);
    return out;
  }, 300);
  EXPECT_TRUE(r.ok) << r.error;
  return r.value;
}

// Event times relative to the first event, in the rows' order.
std::vector<int64_t> event_times() {
  auto reader = io::open_reader(kInput);
  std::vector<int64_t> t;
  std::vector<Event> buf(4096);
  while (size_t n = reader->read(buf))
    for (size_t i = 0; i < n; ++i) t.push_back(buf[i].t_us);
  for (auto& v : t) v -= t.front() == 0 ? 0 : t.front();
  return t;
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
  const auto t = event_times();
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
