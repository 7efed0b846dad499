// Issue 24 end to end through the command line: the host's flow file beside
// an unchanged --host-output, `accuracy` scoring the timed run's rows and
// the host's file (n/a without ground truth), and the sensor size or chip
// reaching the reader of `run` and `golden`.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "tests/support/run_tool.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kSample = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-sample.aedat4";

edflow::test::ToolOutput tool(const std::string& args) { return edflow::test::run_tool(args); }

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {(std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>()};
}

struct Dir {
  fs::path p = fs::temp_directory_path() / ("edflow_deliv_" + std::to_string(::getpid()));
  Dir() { fs::create_directories(p); }
  ~Dir() { fs::remove_all(p); }
  std::string operator/(const std::string& n) const { return (p / n).string(); }
};

TEST(DeliveredAccuracy, HostFlowFileAndRowsAreScoredLikeTheReference) {
  Dir d;
  ASSERT_EQ(tool("run -q --input " + kSample + " --host-output " + (d / "plain.aedat")).code, 0);
  auto r = tool("run -q --input " + kSample + " --rows " + (d / "rows.csv") + " --host-output " +
                (d / "host.aedat") + " --host-flow " + (d / "host.csv"));
  ASSERT_EQ(r.code, 0) << r.text;
  // The sidecar leaves the host's event file byte for byte as it was.
  EXPECT_EQ(slurp(d / "plain.aedat"), slurp(d / "host.aedat"));
  const std::string host = slurp(d / "host.csv");
  EXPECT_EQ(host.rfind("t_us,x,y,p,abmof_word\n", 0), 0u);
  EXPECT_EQ(std::count(host.begin(), host.end(), '\n'), 6676 + 1);  // every event reached the host

  r = tool("accuracy --input " + kSample + " --time first-event --mode sfast --json " + (d / "ref.json"));
  ASSERT_EQ(r.code, 0) << r.text;
  r = tool("accuracy --input " + kSample + " --rows " + (d / "rows.csv") + " --host " + (d / "host.csv") +
           " --json " + (d / "delivered.json") + " --markdown " + (d / "delivered.md"));
  ASSERT_EQ(r.code, 0) << r.text;
  const json ref = json::parse(slurp(d / "ref.json"))["runs"][0]["accuracy"];
  const json j = json::parse(slurp(d / "delivered.json"));
  ASSERT_EQ(j["runs"].size(), 2u);
  for (const auto& run : j["runs"]) {
    const json& a = run["accuracy"];
    EXPECT_EQ(a["valid"], 221) << run["mode"];  // the golden count of valid vectors
    EXPECT_EQ(a["valid"], ref["valid"]);
    EXPECT_DOUBLE_EQ(a["global_flow_pps"]["x"]["mean"].get<double>(), ref["global_flow_pps"]["x"]["mean"].get<double>());
    EXPECT_EQ(run["lost_events"], 0);
    EXPECT_TRUE(a["aee_px"].is_null());  // no ground truth: null, not 0
  }
  EXPECT_EQ(j["runs"][0]["accuracy"]["processed"], 1050);  // the rows carry SFAST's flag: the golden corners
  EXPECT_TRUE(j["runs"][1]["accuracy"]["processed_pct"].is_null());  // the wire does not
  const std::string md = slurp(d / "delivered.md");
  EXPECT_NE(md.find("| n/a |"), std::string::npos) << md;
  EXPECT_EQ(md.find("| 0.00 | 0.00 |"), std::string::npos) << md;
}

TEST(DeliveredAccuracy, SensorSizeAndChipReachTheReader) {
  Dir d;
  // An AEDAT 2.0 file without a chip line: the reader asks for the chip or the size.
  std::string f = "#!AER-DAT2.0\r\n";
  for (uint32_t i = 0; i < 50; ++i) {
    const uint32_t addr = ((10u + i) << 22) | ((20u + i) << 12) | (1u << 11);
    const uint32_t be[2] = {__builtin_bswap32(addr), __builtin_bswap32(100 + 10 * i)};
    f.append(reinterpret_cast<const char*>(be), 8);
  }
  std::ofstream(d / "n.aedat", std::ios::binary) << f;
  auto r = tool("run -q --input " + (d / "n.aedat"));
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.text.find("give the chip or the sensor size"), std::string::npos) << r.text;
  r = tool("run -q --input " + (d / "n.aedat") + " --width 346 --height 260");
  EXPECT_EQ(r.code, 0) << r.text;
  r = tool("run -q --input " + (d / "n.aedat") + " --chip DAVIS346");
  EXPECT_EQ(r.code, 0) << r.text;
  r = tool("golden --input " + (d / "n.aedat") + " --chip DAVIS240");
  EXPECT_EQ(r.code, 0) << r.text;
  r = tool("accuracy --input " + (d / "n.aedat") + " --width 346 --height 260");
  EXPECT_EQ(r.code, 0) << r.text;
}

}  // namespace
