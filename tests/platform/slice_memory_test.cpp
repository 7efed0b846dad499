// RWSlices costs what its slice-RAM accesses cost (models/pe/rw_slices.h):
// each access is served by BramBank::access at the first cycle a port is
// free, so fewer BRAM ports cost exactly the cycles the port arithmetic
// predicts, and the thesis's background clear (§6.4.1, abmof.slice_clear=
// background) shows its early rotations or stalls. Measured from runs of
// the virtual camera.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/run_tool.h"

using nlohmann::json;

namespace {

const std::string kDemo = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-emlb-demo01.aedat4";

const json& pe(const json& r, const std::string& name) { return r["stats"]["top.edflow." + name]; }

uint64_t value(const json& r, const std::string& name, const std::string& stat) {
  return pe(r, name)[stat]["value"].get<uint64_t>();
}

// Cycles of the PE's own work (its cost), whatever it waited for.
uint64_t work_cycles(const json& r, const std::string& name) {
  const double period_ps = 1e6 / r["config"]["clock_mhz"]["value"].get<double>();
  return static_cast<uint64_t>(pe(r, name)["work_time"]["value"].get<double>() / period_ps + 0.5);
}

std::string rw(int s) { return "abmof.s" + std::to_string(s) + ".rw_slices"; }

// Runs with --rows and returns the per-event output rows (SFAST flag, ABMOF word).
json run_rows(const std::string& args, std::string* rows) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("edflow_slice_memory_" + std::to_string(::getpid()) + ".rows.csv");
  const json r = edflow::test::run_edflow(args + " --rows " + path.string());
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  *rows = ss.str();
  std::filesystem::remove(path);
  return r;
}

}  // namespace

// One dense event: every scale reads b + 2r columns of two words from the
// reference slice (slot 1) and from the target slice (slot 2), and clears
// two words of the spare (slot 3) per column. At true dual port the two
// words of a column go through both ports in one cycle; at single port the
// second waits a cycle: one extra cycle per column.
TEST(SliceMemory, TwoReadsOnOnePortInOneCycleCostACycle) {
  const std::string one = "--generate random:rate_meps=1,events=1 --set match.dense=true ";
  const json dual = edflow::test::run_edflow(one);
  const json single = edflow::test::run_edflow(one + "--set memory.ports=single");
  ASSERT_FALSE(dual.is_discarded());
  ASSERT_FALSE(single.is_discarded());
  const int columns[3] = {25 + 6, 13 + 6, 7 + 6};
  const int overhead[3] = {6, 6, 5};
  for (int s = 0; s < 3; ++s) {
    SCOPED_TRACE("scale " + std::to_string(s));
    EXPECT_EQ(work_cycles(dual, rw(s)), static_cast<uint64_t>(columns[s] + overhead[s]));
    EXPECT_EQ(work_cycles(single, rw(s)), static_cast<uint64_t>(2 * columns[s] + overhead[s]));
    EXPECT_EQ(value(dual, rw(s), "port_wait_cycles"), 0u);
    for (const char* slice : {"slice1", "slice2", "slice3"})
      EXPECT_EQ(value(single, rw(s), std::string(slice) + "_wait_cycles"), static_cast<uint64_t>(columns[s]))
          << slice;
    EXPECT_EQ(value(single, rw(s), "slice1_reads"), static_cast<uint64_t>(2 * columns[s]));
    EXPECT_EQ(value(single, rw(s), "slice0_reads"), 1u);  // the event's read-modify-write
    EXPECT_EQ(value(single, rw(s), "slice0_writes"), 1u);
  }
}

// On a real recording the function does not depend on the ports, so the
// same events are matched; each matched event costs b + 2r more cycles per
// scale at single (and simple dual: one read port) than at true dual port,
// and an event without matching costs the same (read, then write: 2).
TEST(SliceMemory, SinglePortCostsOneCyclePerColumnOnARecording) {
  const json dual = edflow::test::run_edflow("--input " + kDemo);
  const json single = edflow::test::run_edflow("--input " + kDemo + " --set memory.ports=single");
  const json simple = edflow::test::run_edflow("--input " + kDemo + " --set memory.ports=simple_dual");
  ASSERT_FALSE(dual.is_discarded());
  ASSERT_FALSE(single.is_discarded());
  ASSERT_FALSE(simple.is_discarded());
  const uint64_t columns[3] = {31, 19, 13};
  for (int s = 0; s < 3; ++s) {
    SCOPED_TRACE("scale " + std::to_string(s));
    const uint64_t events = value(dual, rw(s), "items_in");
    // words read: the event's word, plus 2 x 2 words per column when matched
    const uint64_t matched = (value(dual, rw(s), "words_read") - events) / (4 * columns[s]);
    ASSERT_GT(matched, 0u);
    EXPECT_EQ(value(single, rw(s), "items_in"), events);
    EXPECT_EQ(work_cycles(single, rw(s)) - work_cycles(dual, rw(s)), matched * columns[s]);
    EXPECT_EQ(work_cycles(simple, rw(s)) - work_cycles(dual, rw(s)), matched * columns[s]);
    EXPECT_EQ(work_cycles(dual, rw(s)), 2 * (events - matched) + matched * (columns[s] + (s == 2 ? 5 : 6)));
  }
  // Function unchanged: the same flow comes out.
  EXPECT_EQ(single["output"]["registers"], dual["output"]["registers"]);
}

namespace {

// Frequent rotations: a small area threshold on the recording rotates the
// slices far more often than the 4096-cycle scale-0 clear allows.
const std::string kFrequent = " --set rotation.area_threshold=5";

}  // namespace

TEST(SliceMemory, BackgroundClearCountsEarlyRotations) {
  const json r = edflow::test::run_edflow("--input " + kDemo + kFrequent +
                                          " --set abmof.slice_clear=background");
  ASSERT_FALSE(r.is_discarded());
  const uint64_t rotations = value(r, "abmof.slice_rotator", "rotations");
  ASSERT_GT(rotations, 10u);
  EXPECT_GT(value(r, rw(0), "early_rotations"), 0u);
  EXPECT_GT(value(r, rw(0), "dirty_words"), 0u);
  EXPECT_LE(value(r, rw(0), "early_rotations"), rotations - 1);
  EXPECT_EQ(value(r, rw(0), "rotation_stall_cycles"), 0u);
  // Scale 0 has the most words to clear: never fewer early rotations there.
  EXPECT_GE(value(r, rw(0), "early_rotations"), value(r, rw(2), "early_rotations"));
  bool found = false;
  for (const auto& f : r["findings"])
    found = found || f["code"] == "abmof.rotation_before_clear";
  EXPECT_TRUE(found) << r["findings"].dump();
}

TEST(SliceMemory, BackgroundClearStallsEarlyRotations) {
  const std::string base = "--input " + kDemo + kFrequent + " --set abmof.slice_clear=background";
  std::string stall_rows, full_rows;
  const json stall = run_rows(base + " --set abmof.stall_early_rotation=true", &stall_rows);
  const json full = run_rows("--input " + kDemo + kFrequent + " --set abmof.clear=Full", &full_rows);
  ASSERT_FALSE(stall.is_discarded());
  ASSERT_FALSE(full.is_discarded());
  EXPECT_EQ(value(stall, rw(0), "early_rotations"), 0u);
  EXPECT_GT(value(stall, rw(0), "rotation_stall_cycles"), 0u);
  // The stall shows as back-pressure on SliceRotator.
  EXPECT_GT(value(stall, "abmof.slice_rotator", "backpressure_time"),
            value(full, "abmof.slice_rotator", "backpressure_time"));
  // Waiting for the clear, every slice is clean when written: every event's
  // output is that of the ideal full clear, only later.
  ASSERT_GT(stall_rows.size(), 1000u);
  EXPECT_TRUE(stall_rows == full_rows);
}

TEST(SliceMemory, BackgroundClearKeepsUpWithInfrequentRotations) {
  std::string rows, full_rows;
  const json r = run_rows("--input " + kDemo + " --set abmof.slice_clear=background", &rows);
  const json full = run_rows("--input " + kDemo + " --set abmof.clear=Full", &full_rows);
  ASSERT_FALSE(r.is_discarded());
  ASSERT_GT(value(r, "abmof.slice_rotator", "rotations"), 1u);
  for (int s = 0; s < 3; ++s) {
    EXPECT_EQ(value(r, rw(s), "early_rotations"), 0u);
    EXPECT_EQ(value(r, rw(s), "port_wait_cycles"), 0u);  // no access lands on a slice being cleared
  }
  ASSERT_GT(rows.size(), 1000u);
  EXPECT_TRUE(rows == full_rows);  // no dirty words: the thesis's clean slices
}

// The clear is a function of the time the rotation reaches RWSlices, which
// temporal decoupling does not change.
TEST(SliceMemory, BackgroundClearIsTheSameWithoutDecoupling) {
  for (const char* stall : {"false", "true"}) {
    const std::string args = "--input " + kDemo + kFrequent +
                             " --set abmof.slice_clear=background --set abmof.stall_early_rotation=" + stall;
    const json a = edflow::test::run_edflow(args);
    const json b = edflow::test::run_edflow(args + " --set quantum_us=0");
    ASSERT_FALSE(a.is_discarded());
    ASSERT_FALSE(b.is_discarded());
    for (int s = 0; s < 3; ++s) EXPECT_EQ(pe(a, rw(s)), pe(b, rw(s))) << "stall " << stall << " scale " << s;
    EXPECT_EQ(a["run"]["simulated_time_s"], b["run"]["simulated_time_s"]) << stall;
    EXPECT_EQ(a["output"], b["output"]) << stall;
  }
}

namespace {

// A report without what names the run or the settings: the statistics of
// every PE and FIFO, the output, findings and the simulated time.
json outcome(json r) {
  for (const char* k : {"command", "config", "created"}) r.erase(k);
  const json simulated = r["run"]["simulated_time_s"];
  r.erase("run");
  r["simulated_time_s"] = simulated;
  return r;
}

}  // namespace

// RWSlices works the port accounting out in closed form where no port can
// be contended (true dual port, no hold on the banks it touches) and serves
// every access through BramBank::access otherwise, or always with
// memory.per_access_ports=true. Both must give the same report, to the
// per-bank counts, wait cycles, conflicts and every event's time, at every
// port mode and clear mode: on a dense synthetic stream (every event
// matched at every scale) and on the recording.
TEST(SliceMemory, ClosedFormPortAccountingEqualsPerAccess) {
  const std::string dense =
      "--generate random:rate_meps=2,events=4000 --set match.dense=true" + kFrequent;
  std::vector<std::string> runs;
  for (const char* ports : {"true_dual", "simple_dual", "single"})
    for (const char* clear : {"", " --set abmof.slice_clear=background",
                              " --set abmof.slice_clear=background --set abmof.stall_early_rotation=true"})
      runs.push_back(dense + " --set memory.ports=" + ports + clear);
  runs.push_back("--input " + kDemo);
  for (const char* stall : {"false", "true"})
    runs.push_back("--input " + kDemo + kFrequent +
                   " --set abmof.slice_clear=background --set abmof.stall_early_rotation=" + stall);
  for (const std::string& args : runs) {
    SCOPED_TRACE(args);
    const json fast = edflow::test::run_edflow(args);
    const json slow = edflow::test::run_edflow(args + " --set memory.per_access_ports=true");
    ASSERT_FALSE(fast.is_discarded());
    ASSERT_FALSE(slow.is_discarded());
    EXPECT_GT(value(fast, rw(0), "words_read"), 0u);
    const json a = outcome(fast), b = outcome(slow);
    EXPECT_EQ(a, b) << json::diff(a, b).dump().substr(0, 2000);
  }
}
