// The thesis variant closes the feedback loop in hardware: ABMOF's feedback
// k sets the area threshold of both slice rotators, SFAST's and ABMOF's
// (reference/edflow_reference.cpp). On a synthetic camera pan k steps away
// from 700 and SFAST's rotations then depend on it, so the timed camera
// computes what the untimed reference computes only if its SFAST follows
// k too (it did not: the rows differed from event 156,543 on, silently).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "tests/support/run_tool.h"

namespace fs = std::filesystem;

namespace {

const std::string kPan = std::string(EDFLOW_SOURCE_DIR) + "/scenarios/synth/camera_pan.toml";

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

int shell(const std::string& args) { return edflow::test::run_tool(args).code; }

TEST(ThesisFeedback, TimedSfastFollowsTheFeedbackKLikeTheReference) {
  const fs::path dir = fs::temp_directory_path() / ("edflow_thesis_fb_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path pan = dir / "pan.aedat", timed = dir / "timed.csv", untimed = dir / "untimed.csv";
  ASSERT_EQ(shell("synth " + kPan + " -o " + pan.string()), 0);
  ASSERT_EQ(shell("golden --input " + pan.string() + " --variant thesis --out " +
                  untimed.string()),
            0);
  const auto report = edflow::test::run_edflow("--input " + pan.string() +
                                               " --variant thesis --rows " + timed.string());
  const auto t = lines_of(timed), u = lines_of(untimed);
  fs::remove_all(dir);
  ASSERT_GT(u.size(), 200000u);  // past event 156,543, where k first matters
  ASSERT_EQ(t.size(), u.size());
  size_t first = 0;
  while (first < t.size() && t[first] == u[first]) ++first;
  EXPECT_EQ(first, t.size()) << "first differing row: timed '" << t[first] << "', untimed '"
                             << u[first] << "'";
}

}  // namespace
