// The timed virtual camera computes what the camera as built computes: for
// each golden stream, the per-event SFAST corner flag and ABMOF word that
// come out of the timed pipeline (AER, DVS FIFO, SFAST and ABMOF PEs, output
// packer) equal the HLS C models' on every event, and the final status
// registers equal theirs. Temporal decoupling changes none of it.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>
#include <zlib.h>

#include "tests/support/run_tool.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kGolden = std::string(EDFLOW_SHARED_DIR) + "/golden/";

std::vector<std::string> gz_lines(const std::string& path) {
  std::vector<std::string> lines;
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) return lines;
  char buf[256];
  while (gzgets(f, buf, sizeof buf)) {
    std::string s(buf);
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    lines.push_back(s);
  }
  gzclose(f);
  return lines;
}

std::vector<std::string> lines_of(const fs::path& p) {
  std::vector<std::string> lines;
  std::ifstream f(p);
  for (std::string s; std::getline(f, s);) lines.push_back(s);
  return lines;
}

json run_platform(const std::string& name, const std::string& extra, const fs::path& rows) {
  return edflow::test::run_edflow("--input " + kGolden + name + ".events.csv.gz --rows " + rows.string() + " " +
                                  extra);
}

void expect_golden(const std::string& name, const json& sfast_status, const json& abmof_status,
                   const std::string& extra = "") {
  // The pid too: /tmp is shared with other checkouts running this test at once.
  const fs::path rows =
      fs::temp_directory_path() / ("edflow_golden_" + name + "_" + std::to_string(::getpid()) + ".rows.csv");
  const json report = run_platform(name, extra, rows);
  ASSERT_FALSE(report.is_discarded());
  const auto got = lines_of(rows);
  const auto want = gz_lines(kGolden + name + ".hls.csv.gz");
  const auto events = gz_lines(kGolden + name + ".events.csv.gz");
  ASSERT_GT(want.size(), 1u);
  ASSERT_EQ(got.size(), want.size()) << "the timed platform output " << got.size() - 1
                                     << " rows for " << want.size() - 1 << " events (drops?)";
  for (size_t i = 0; i < want.size(); ++i)
    ASSERT_EQ(got[i], want[i]) << "first difference at row " << i << "; input (i,t_us,x,y,p) = "
                               << (i < events.size() ? events[i] : "?") << "; timed model: " << got[i]
                               << "; as built: " << want[i];
  EXPECT_EQ(report["output"]["registers"]["sfast"], sfast_status);
  EXPECT_EQ(report["output"]["registers"]["abmof"], abmof_status);
  fs::remove(rows);
}

json sfast(uint64_t in, uint64_t out, uint64_t corners) {
  return {{"events_in", in}, {"events_out", out}, {"corners", corners}, {"threshold", 3}, {"area_threshold", 700}};
}
json abmof(int dts, int area, int fb, int count, int sum, int target) {
  return {{"delta_ts", dts}, {"area_threshold", area}, {"feedback_threshold", fb},
          {"vector_count", count}, {"radius_sum", sum}, {"average_target", target}};
}

}  // namespace

TEST(GoldenPlatform, Davis346Sample) {
  expect_golden("davis346_sample", sfast(6676, 13352, 1050), abmof(136, 700, 700, 0, 0, 30));
}

TEST(GoldenPlatform, SyntheticSquare) {
  expect_golden("synthetic_square", sfast(100000, 200000, 4999), abmof(67, 700, 1102, 346, 6920, 30));
}

TEST(GoldenPlatform, EmlbDemo01) {
  expect_golden("davis346_emlb_demo01", sfast(319512, 639024, 50736),
                abmof(23, 700, 1641, 1528, 49187, 30));
}

TEST(GoldenPlatform, NoDecouplingGivesTheSameRowsAndStatistics) {
  const fs::path a = fs::temp_directory_path() / ("edflow_q0_" + std::to_string(::getpid()) + ".rows"),
                 b = fs::temp_directory_path() / ("edflow_q1_" + std::to_string(::getpid()) + ".rows");
  json ra = run_platform("davis346_sample", "--set quantum_us=0", a);
  json rb = run_platform("davis346_sample", "--set quantum_us=100000", b);
  EXPECT_EQ(lines_of(a), lines_of(b));
  const json patch = json::diff(ra["stats"], rb["stats"]);
  EXPECT_TRUE(patch.empty()) << patch.dump().substr(0, 2000);
  fs::remove(a);
  fs::remove(b);
}
