// edflow-vp render --video (issue 20): the frames of a run's flow as one
// video file, read back here with OpenCV's VideoCapture (an independent
// reader): one frame per slice, the PNG frames' size; a wrong name, a
// folder that is missing and an error in the middle of the rows are clear
// errors that leave a previous video as it was and no temporary behind.
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "tests/pictures/picture_tool.h"

namespace fs = std::filesystem;
using namespace edflow::test;

namespace {

const std::string& sample_rows(const TempDir& dir) {
  static std::string rows;
  rows = dir / "rows.csv";
  EXPECT_EQ(run_command(kTool + " run --quiet --input " + kSample + " --rows " + rows, dir), 0);
  return rows;
}

int frames_decoded(const std::string& path, cv::Size* size) {
  cv::VideoCapture c(path);
  EXPECT_TRUE(c.isOpened()) << path;
  int n = 0;
  cv::Mat f;
  while (c.read(f)) {
    *size = f.size();
    ++n;
  }
  return n;
}

TEST(RenderVideo, OneFramePerSliceReadBack) {
  TempDir dir("video");
  const std::string rows = sample_rows(dir);
  const std::string render = kTool + " render --input " + kSample + " --rows " + rows;
  for (const char* name : {"flow.avi", "flow.mp4"}) {
    ASSERT_EQ(run_command(render + " --out " + (dir / "png") + " --video " + (dir / name), dir), 0) << name;
    cv::Size size;
    EXPECT_EQ(frames_decoded(dir / name, &size), 3) << name;  // the sample's 2 rotations: 3 slices
    const cv::Mat png = cv::imread(dir / "png/frame_00000.png");
    EXPECT_EQ(size, cv::Size(png.cols + png.cols % 2, png.rows + png.rows % 2)) << name;
  }
  // A frame per 20 ms of events: the sample's 170 ms make 9.
  ASSERT_EQ(run_command(render + " --step-us 20000 --scale 1 --video " + (dir / "steps.avi"), dir), 0);
  cv::Size size;
  EXPECT_EQ(frames_decoded(dir / "steps.avi", &size), 9);
  EXPECT_EQ(size.width % 2, 0);
}

TEST(RenderVideo, ClearErrorsKeepThePreviousVideo) {
  TempDir dir("video_errors");
  const std::string rows = sample_rows(dir);
  const std::string render = kTool + " render --input " + kSample + " --video ";
  std::string err;
  EXPECT_NE(run_command(render + (dir / "flow.mkv") + " --rows " + rows, dir, &err), 0);
  EXPECT_NE(err.find("--video " + (dir / "flow.mkv") + ": the name must end in .avi"), std::string::npos) << err;
  EXPECT_NE(run_command(render + (dir / "no/such/flow.avi") + " --rows " + rows, dir, &err), 0);
  EXPECT_NE(err.find("--video"), std::string::npos) << err;
  // A row that breaks off after the first slice: no video, the old one kept.
  std::ofstream(dir / "flow.avi") << "previous";
  std::string text = text_of(rows);
  text.resize(text.find('\n', text.size() * 2 / 3) + 1);
  std::ofstream(dir / "cut.csv") << text << "garbage\n";
  EXPECT_NE(run_command(render + (dir / "flow.avi") + " --rows " + (dir / "cut.csv"), dir, &err), 0);
  EXPECT_NE(err.find("not a row of"), std::string::npos) << err;
  EXPECT_EQ(text_of(dir / "flow.avi"), "previous");
  for (auto& e : fs::directory_iterator(dir.path))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

}  // namespace
