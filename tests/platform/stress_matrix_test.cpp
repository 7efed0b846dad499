// Generated streams over the rates, USB bandwidths, quanta and thread
// layouts a user may pick: every run must end, and the quantum (temporal
// decoupling) must change nothing but the speed. Before the fix of issue 18
// a writer paused on a FIFO's programmable full flag (the output packer on
// the USB FIFO, the multiplexer on the IPs' input FIFO) and its reader,
// asking the FIFO's level at its own later time, waited for each other's
// horizon: with decoupling on, `row` at 20 Meps spun for ever past ~45,000
// events. Each case runs under the --max-wall-s watchdog and a hard limit,
// so a hang fails here, naming the case, instead of stalling CI.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <string>
#include <vector>

#include <unistd.h>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/spawn_tool.h"

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

struct Case {
  std::string pattern;
  double rate_meps;
  double usb_mbyte_s;
  bool fused;
  uint64_t events;
  std::string name() const {
    return fmt::format("{}:rate_meps={},events={} usb {} MB/s {}", pattern, rate_meps, events,
                       usb_mbyte_s, fused ? "fused" : "thread per PE");
  }
};

// 0: decoupling off; 1000 us: the default; 1 s.
const std::vector<std::string> kQuanta = {"0", "1000", "1000000"};

// The report of one run, or a failure naming the case and how it ended.
json run_case(const Case& c, const std::string& quantum) {
  const fs::path report = fs::temp_directory_path() /
                          fmt::format("edflow_stress_{}_{}.json", ::getpid(), quantum);
  fs::remove(report);
  const auto r = edflow::test::spawn_edflow(
      {"run", "--quiet", "--report", report.string(), "--max-wall-s", "20", "--generate",
       fmt::format("{}:rate_meps={},events={}", c.pattern, c.rate_meps, c.events), "--set",
       fmt::format("usb.bandwidth_mbyte_s={}", c.usb_mbyte_s), "--set", "quantum_us=" + quantum,
       "--set", fmt::format("fuse_stages={}", c.fused)},
      {.limit_s = 40});
  const std::string where = c.name() + " quantum_us=" + quantum;
  EXPECT_FALSE(r.timed_out) << where << ": still running after 40 s (killed)";
  EXPECT_TRUE(r.exited && r.exit_code == 0)
      << where << ": exit " << r.exit_code << " signal " << r.signal << " after " << r.wall_s << " s";
  std::ifstream f(report);
  json j = json::parse(f, nullptr, false);
  fs::remove(report);
  EXPECT_FALSE(j.is_discarded()) << where << ": no report";
  if (!j.is_discarded()) {
    EXPECT_EQ(j["run"]["status"], "completed") << where;
  }
  return j;
}

// What the quantum must not change: every statistic and result.
json timing_free(const json& r) {
  if (r.is_discarded()) return r;
  return {{"pes", r["pes"]},
          {"fifos", r["fifos"]},
          {"drops", r["drops"]},
          {"output", r.value("output", json())},
          {"simulated_time_s", r["run"]["simulated_time_s"]},
          {"events_in", r["run"]["events_in"]}};
}

void check(const Case& c) {
  // The three runs at once: each is one process, mostly start-up.
  std::vector<std::future<json>> runs;
  for (const auto& q : kQuanta)
    runs.push_back(std::async(std::launch::async, [&c, q] { return timing_free(run_case(c, q)); }));
  const json ref = runs[0].get();
  for (size_t i = 1; i < runs.size(); ++i) {
    const std::string& q = kQuanta[i];
    const json r = runs[i].get();
    const json patch = json::diff(ref, r);
    EXPECT_TRUE(patch.empty()) << c.name() << ": quantum_us=" << q << " differs from quantum_us=0: "
                               << patch.dump().substr(0, 1500);
  }
}

std::vector<Case> matrix() {
  std::vector<Case> out;
  for (const char* p : {"row", "rows", "random"})
    for (double rate : {1.0, 5.0, 20.0, 30.0})
      for (double usb : {40.0, 8.0, 1000.0})
        for (bool fused : {true, false}) out.push_back({p, rate, usb, fused, 4000});
  // The cases that hung before, at the sizes that did.
  for (bool fused : {true, false}) {
    out.push_back({"row", 20, 40, fused, 50000});
    out.push_back({"row", 30, 40, fused, 80000});
  }
  return out;
}

class StressMatrix : public testing::TestWithParam<Case> {};

TEST_P(StressMatrix, EndsAndTheQuantumChangesNothing) { check(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Generated, StressMatrix, testing::ValuesIn(matrix()),
                         [](const testing::TestParamInfo<Case>& i) {
                           const Case& c = i.param;
                           return fmt::format("{}_{}meps_usb{}_{}_{}ev", c.pattern, int(c.rate_meps),
                                              int(c.usb_mbyte_s), c.fused ? "fused" : "threads",
                                              c.events);
                         });

}  // namespace
