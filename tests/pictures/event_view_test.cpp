// edflow-vp render --event N (issue 20): for one event, the boxes drawn per
// scale are where the run's row says the hardware found its vector: the
// best target blocks' offsets from their search areas' centres add up, as
// 4 OF2 + 2 OF1 + OF0, to the row's (ofx, ofy); each search area sits at
// the reference block moved by its initial offset; and the picture has the
// boxes' colours at the corners the sidecar JSON gives. A run with other
// parameters than the reference's is told apart; a non-corner event and one
// past the end are clear errors.
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/pictures/picture_tool.h"

using namespace edflow::test;
using nlohmann::json;

namespace {

struct Row {
  int64_t i;
  bool corner, valid;
  int ofx, ofy;
};

std::vector<Row> read_rows(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);
  std::vector<Row> rows;
  while (std::getline(f, line)) {
    std::stringstream ss(line);
    std::string c[7];
    for (auto& cell : c) std::getline(ss, cell, ',');
    rows.push_back({std::stoll(c[0]), c[1] == "1", c[4] == "1", c[5].empty() ? 0 : std::stoi(c[5]),
                    c[6].empty() ? 0 : std::stoi(c[6])});
  }
  return rows;
}

cv::Vec3b colour_at(const cv::Mat& img, const json& corner_xy) {
  return img.at<cv::Vec3b>(corner_xy[1].get<int>(), corner_xy[0].get<int>());
}

// The box's two drawn corners have its colour (unless `over` covers them).
void expect_box(const cv::Mat& img, const json& box, cv::Vec3b colour, const json* over, const std::string& what) {
  const json& p = box["image"];
  for (const json& xy : {json{p[0], p[1]}, json{p[2], p[3]}}) {
    if (over && ((*over)["image"][0] == xy[0] || (*over)["image"][2] == xy[0]) &&
        ((*over)["image"][1] == xy[1] || (*over)["image"][3] == xy[1]))
      continue;
    EXPECT_EQ(colour_at(img, xy), colour) << what << " at " << xy.dump();
  }
}

void check_event(const TempDir& dir, const std::string& rows, const Row& r) {
  const std::string cmd = kTool + " render --input " + kSample + " --rows " + rows + " --out " + (dir / "ev") +
                          " --event " + std::to_string(r.i);
  std::string err;
  ASSERT_EQ(run_command(cmd, dir, &err), 0) << err;
  const std::string base = dir / ("ev/event_" + std::to_string(r.i));
  const json j = json::parse(text_of(base + ".json"));
  const cv::Mat img = cv::imread(base + ".png");
  ASSERT_FALSE(img.empty());
  EXPECT_TRUE(j["row"]["same_as_reference"].get<bool>());
  EXPECT_EQ(j["result"]["valid"].get<bool>(), r.valid);
  ASSERT_EQ(j["scales"].size(), 3u);
  int ofx = 0, ofy = 0;
  for (const json& s : j["scales"]) {
    const int scale = s["scale"];
    const json &rb = s["rb"]["slice"], &sa = s["sa"]["slice"];
    EXPECT_EQ((sa[0].get<int>() + sa[2].get<int>()) / 2 - (rb[0].get<int>() + rb[2].get<int>()) / 2, s["init"][0]);
    EXPECT_EQ((sa[1].get<int>() + sa[3].get<int>()) / 2 - (rb[1].get<int>() + rb[3].get<int>()) / 2, s["init"][1]);
    EXPECT_EQ(rb[2].get<int>() - rb[0].get<int>() + 1, s["block"]);
    EXPECT_EQ(sa[2].get<int>() - sa[0].get<int>() + 1, s["block"].get<int>() + 6);
    expect_box(img, s["rb"], {0, 255, 0}, nullptr, "RB");
    if (!s.contains("tb")) continue;
    const json& tb = s["tb"]["slice"];
    ofx += (1 << scale) * ((tb[0].get<int>() + tb[2].get<int>()) / 2 - (sa[0].get<int>() + sa[2].get<int>()) / 2);
    ofy += (1 << scale) * ((tb[1].get<int>() + tb[3].get<int>()) / 2 - (sa[1].get<int>() + sa[3].get<int>()) / 2);
    expect_box(img, s["tb"], {0, 0, 255}, nullptr, "TB");
    expect_box(img, s["sa"], {0, 255, 255}, &s["tb"], "SA");
  }
  if (r.valid) {
    EXPECT_EQ(ofx, r.ofx) << "event " << r.i;
    EXPECT_EQ(ofy, r.ofy) << "event " << r.i;
  }
}

TEST(RenderEvent, BoxesWhereTheRowsVectorWasFound) {
  TempDir dir("event");
  const std::string rows = dir / "rows.csv";
  ASSERT_EQ(run_command(kTool + " run --quiet --input " + kSample + " --rows " + rows, dir), 0);
  std::vector<Row> valid, rejected;
  for (const Row& r : read_rows(rows))
    if (r.corner) (r.valid ? valid : rejected).push_back(r);
  ASSERT_GT(valid.size(), 10u);
  ASSERT_FALSE(rejected.empty());
  for (const size_t k : {size_t{0}, valid.size() / 2, valid.size() - 1}) check_event(dir, rows, valid[k]);
  check_event(dir, rows, rejected.back());
}

TEST(RenderEvent, OtherParametersNonCornersAndThePastAreErrors) {
  TempDir dir("event_errors");
  const std::string rows = dir / "rows.csv";
  ASSERT_EQ(run_command(kTool + " run --quiet --input " + kSample + " --rows " + rows, dir), 0);
  const auto all = read_rows(rows);
  int64_t corner = -1;
  for (const Row& r : all)
    if (r.corner && r.valid) corner = r.i;
  const std::string cmd = kTool + " render --input " + kSample + " --out " + (dir / "ev") + " --event ";
  std::string err;
  // The run's rows against a reference whose SAD limit rejects every vector.
  const std::string strict = " --rows " + rows + " --set match.sad_limit_fraction=0.01";
  EXPECT_EQ(run_command(cmd + std::to_string(corner) + strict, dir, &err), 1);
  EXPECT_NE(err.find("differs from the reference"), std::string::npos) << err;
  EXPECT_NE(run_command(cmd + "0", dir, &err), 0);
  EXPECT_NE(err.find("--event 0: not a corner"), std::string::npos) << err;
  EXPECT_NE(run_command(cmd + std::to_string(all.size()), dir, &err), 0);
  EXPECT_NE(err.find("has only " + std::to_string(all.size()) + " events"), std::string::npos) << err;
}

}  // namespace
