// The display mode drives the VGA path (thesis §5.3.4, A.5):
// EventStreamToConstantCntFrameStream renders constant-duration frames of
// the events eventStreamDuplicate sends to VGA.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include "platforms/davis346zynq/pl/event_stream_to_frame.h"
#include "platforms/davis346zynq/run_platform.h"
#include "tests/support/isolated.h"

using namespace edflow;
using nlohmann::json;

namespace {

std::string temp_dir(const std::string& name) {
  return std::string(EDFLOW_BINARY_DIR) + "/" + name + "_" + std::to_string(::getpid());
}

size_t png_files(const std::string& dir) {
  size_t n = 0;
  for (auto& f : std::filesystem::directory_iterator(dir)) n += f.path().extension() == ".png";
  return n;
}

json run_vga(const std::string& dir, const std::string& script) {
  auto r = test::run_isolated([&] {
    davis::RunRequest req;
    req.input = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-sample.aedat4";
    req.progress = false;
    req.vga_frames = dir;
    req.console_script = dir + ".script";
    std::ofstream(req.console_script) << script;
    auto res = davis::run_platform(req);
    std::filesystem::remove(req.console_script);
    return json{{"ok", res.ok}, {"report", res.report}};
  });
  EXPECT_TRUE(r.ok) << r.error;
  return r.value;
}

}  // namespace

TEST(VgaFrames, SliceModeCountsEventsPerPixelInConstantFrames) {
  const std::string dir = temp_dir("vga_unit");
  {
    davis::EventStreamToConstantCntFrameStream f(dir, 8, 4, 1000, davis::VgaFrameMode::Slice);
    f.add(Event{100, 2, 1, 1}, false, 0, 0);
    f.add(Event{200, 2, 1, 0}, false, 0, 0);
    f.add(Event{3500, 5, 3, 1}, false, 0, 0);  // two empty frames in between
    f.finish();
    EXPECT_EQ(f.frames(), 4u);
    EXPECT_EQ(f.events(), 3u);
  }
  const cv::Mat first = cv::imread(dir + "/frame_000000.png", cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(first.empty());
  EXPECT_EQ(first.at<uint8_t>(1, 2), 2 * 0x14);
  EXPECT_EQ(cv::countNonZero(first), 1);
  EXPECT_EQ(cv::countNonZero(cv::imread(dir + "/frame_000001.png", cv::IMREAD_GRAYSCALE)), 0);
  EXPECT_EQ(cv::imread(dir + "/frame_000003.png", cv::IMREAD_GRAYSCALE).at<uint8_t>(3, 5), 0x14);
  std::filesystem::remove_all(dir);
  EXPECT_THROW(davis::parse_vga_frame_mode("rgb"), std::invalid_argument);
}

TEST(VgaFrames, DisplayModeSendsEventsToVgaFromItsTime) {
  const std::string dir = temp_dir("vga_run");
  const json j = run_vga(dir, "at 0 ms cycle display_mode\n");  // jAER -> VGA
  ASSERT_TRUE(j["ok"].get<bool>());
  const json& v = j["report"]["output"]["vga"];
  EXPECT_GT(v["frames"].get<uint64_t>(), 1u);
  EXPECT_EQ(png_files(dir), v["frames"].get<size_t>());
  EXPECT_GT(v["events"].get<uint64_t>(), 0u);
  // The firmware takes the key after its boot menu: earlier events went to jAER only.
  EXPECT_GT(v["events_not_displayed"].get<uint64_t>(), 0u);
  EXPECT_EQ(v["events"].get<uint64_t>() + v["events_not_displayed"].get<uint64_t>(),
            j["report"]["output"]["host"]["events"].get<uint64_t>());
  EXPECT_EQ(j["report"]["output"]["ps"]["display_mode"]["mode"], "VGA");
  std::filesystem::remove_all(dir);

  const std::string none = temp_dir("vga_jaer");
  const json k = run_vga(none, "at 10 ms show display_mode\n");  // stays jAER
  EXPECT_EQ(k["report"]["output"]["vga"]["frames"], 0);
  EXPECT_EQ(png_files(none), 0u);
  std::filesystem::remove_all(none);
}
