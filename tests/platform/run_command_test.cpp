// `edflow-vp run` end to end: real recordings give a report from the
// model's own activity; bad input gives one clear line and a non-zero exit.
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

const std::string kData = std::string(EDFLOW_SHARED_DIR) + "/data";

// `edflow-vp run ARGS --quiet`, its exit code and what it printed on stderr.
edflow::test::ToolOutput run(const std::string& args) {
  edflow::test::ToolOptions stderr_only;
  stderr_only.stderr_only = true;
  return edflow::test::run_tool("run " + args + " --quiet", stderr_only);
}

fs::path temp_file(const std::string& name, const std::string& content) {
  const fs::path p = fs::temp_directory_path() / ("edflow_run_" + std::to_string(::getpid()) + name);
  std::ofstream(p, std::ios::binary) << content;
  return p;
}

json read_json(const fs::path& p) {
  std::ifstream f(p);
  return json::parse(f);
}

size_t lines(const std::string& s) { return static_cast<size_t>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST(RunCommand, SampleRecordingGivesReportFromModelActivity) {
  const fs::path report = fs::temp_directory_path() / ("edflow_run_sample_" + std::to_string(::getpid()) + ".json");
  auto r = run("--input " + kData + "/davis346-sample.aedat4 --report " + report.string());
  ASSERT_EQ(r.code, 0) << r.text;
  const json j = read_json(report);
  EXPECT_EQ(j["schema_version"], 1);
  EXPECT_EQ(j["run"]["status"], "completed");
  EXPECT_EQ(j["run"]["events_in"], 6676);
  EXPECT_EQ(j["input"]["sha256"].get<std::string>().size(), 64u);
  EXPECT_EQ(j["input"]["format"], "aedat4");
  // Every event reaches the host at this low rate; the II of the DVS state
  // machine is the AER handshake cost (5, 8 or 20 cycles, or more when idle).
  EXPECT_EQ(j["output"]["host"]["events"], 6676);
  const auto& sm = j["pes"]["top.davis_controller.dvs_state_machine"];
  EXPECT_EQ(sm["items_in"], 6676);
  EXPECT_GE(sm["ii_cycles"]["min"].get<double>(), 5.0);
  EXPECT_GT(j["fifos"]["top.usb_fifo"]["occupancy"]["max"].get<int>(), 0);
  EXPECT_TRUE(j["config"].contains("aer.dvs_fifo_depth"));
  // --quiet: a completed run writes nothing on the terminal (no debug
  // output left in the models, no progress line).
  EXPECT_EQ(r.text, "");
  fs::remove(report);
}

TEST(RunCommand, MissingFileIsOneClearLine) {
  auto r = run("--input /nonexistent/file.aedat4");
  EXPECT_NE(r.code, 0);
  EXPECT_EQ(lines(r.text), 1u) << r.text;
  EXPECT_NE(r.text.find("/nonexistent/file.aedat4"), std::string::npos) << r.text;
}

TEST(RunCommand, EmptyFileIsOneClearLine) {
  const auto p = temp_file("empty.aedat4", "");
  auto r = run("--input " + p.string());
  EXPECT_EQ(r.code, 1) << r.text;
  EXPECT_EQ(lines(r.text), 1u) << r.text;
  EXPECT_NE(r.text.find(p.string()), std::string::npos) << r.text;
  fs::remove(p);
}

TEST(RunCommand, UnknownFormatIsOneClearLine) {
  const auto p = temp_file("unknown.bin", std::string("\x01\x02\x03\x04 not an event file\xff", 24));
  auto r = run("--input " + p.string());
  EXPECT_EQ(r.code, 1) << r.text;
  EXPECT_EQ(lines(r.text), 1u) << r.text;
  EXPECT_NE(r.text.find(p.string()), std::string::npos) << r.text;
  fs::remove(p);
}

TEST(RunCommand, TruncatedFileIsOneClearLine) {
  std::ifstream f(kData + "/davis346-sample.aedat4", std::ios::binary);
  std::string data((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const auto p = temp_file("truncated.aedat4", data.substr(0, data.size() / 3));
  auto r = run("--input " + p.string());
  EXPECT_EQ(r.code, 1) << r.text;
  EXPECT_EQ(lines(r.text), 1u) << r.text;
  EXPECT_NE(r.text.find("truncated"), std::string::npos) << r.text;
  fs::remove(p);
}

TEST(RunCommand, UnknownParameterIsNamed) {
  auto r = run("--input " + kData + "/davis346-sample.aedat4 --set aer.no_such=3");
  EXPECT_EQ(r.code, 1) << r.text;
  EXPECT_NE(r.text.find("aer.no_such"), std::string::npos) << r.text;
}

TEST(RunCommand, ImpossibleParameterIsNamed) {
  auto r = run("--input " + kData + "/davis346-sample.aedat4 --set aer.dvs_fifo_depth=0");
  EXPECT_EQ(r.code, 1) << r.text;
  EXPECT_NE(r.text.find("aer.dvs_fifo_depth"), std::string::npos) << r.text;
}
