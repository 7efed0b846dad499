// How a run ends early: SIGTERM like Ctrl-C, and the --max-wall-s
// watchdog. Each writes the report, marked interrupted with the reason, and
// exits non-zero (130 for a signal, 124 for the watchdog). Before, SIGTERM
// was only noted, so `timeout` could not stop a run that did not drain.
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/spawn_tool.h"

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// Minutes of work at the default settings: a run that must be stopped.
const std::string kLong = "random:rate_meps=1,events=200000000";

struct Report {
  fs::path path = fs::temp_directory_path() / ("edflow_stop_" + std::to_string(::getpid()) + ".json");
  Report() { fs::remove(path); }
  ~Report() { fs::remove(path); }
  json read() const {
    std::ifstream f(path);
    return json::parse(f, nullptr, false);
  }
};

void expect_interrupted(const json& j, const char* reason) {
  ASSERT_FALSE(j.is_discarded()) << "no report";
  EXPECT_EQ(j["run"]["status"], "interrupted");
  EXPECT_EQ(j["run"]["stop"]["reason"], reason);
  EXPECT_EQ(j["run"]["stop"]["drained"], true);
  const auto in = j["run"]["events_in"].get<uint64_t>();
  EXPECT_GT(in, 0u);
  EXPECT_LT(in, 200000000u);
  // Drained: what entered was simulated to the end.
  EXPECT_EQ(j["output"]["host"]["events"].get<uint64_t>(), in);
}

TEST(RunStop, SigtermWritesAnInterruptedReport) {
  Report report;
  const auto r = edflow::test::spawn_edflow({"run", "--quiet", "--generate", kLong, "--report",
                                             report.path.string()},
                                            {.limit_s = 30, .send_signal = SIGTERM, .signal_after_s = 0.5});
  ASSERT_FALSE(r.timed_out) << "SIGTERM did not stop the run";
  EXPECT_TRUE(r.exited);
  EXPECT_EQ(r.exit_code, 130);
  expect_interrupted(report.read(), "signal");
}

TEST(RunStop, TheWatchdogStopsARunAndSaysSo) {
  Report report;
  const auto r = edflow::test::spawn_edflow({"run", "--quiet", "--generate", kLong, "--max-wall-s",
                                             "0.5", "--report", report.path.string()},
                                            {.limit_s = 30});
  ASSERT_FALSE(r.timed_out) << "the watchdog did not stop the run";
  EXPECT_TRUE(r.exited);
  EXPECT_EQ(r.exit_code, 124);
  EXPECT_LT(r.wall_s, 10.0);
  expect_interrupted(report.read(), "watchdog");
}

TEST(RunStop, ABadWatchdogValueIsRefused) {
  for (const char* v : {"-1", "nan", "1e10"}) {
    const auto r = edflow::test::spawn_edflow({"run", "--quiet", "--generate", "row:events=10",
                                               "--max-wall-s", v},
                                              {.limit_s = 30});
    EXPECT_TRUE(r.exited && r.exit_code != 0 && r.exit_code != 124) << v;
  }
}

}  // namespace
