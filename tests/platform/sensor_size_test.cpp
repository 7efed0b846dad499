// "What about a 1280x720 sensor?": with --sensor the IPs are rebuilt for it
// (slice memories and address width from slice_geometry.h), the timed
// camera still computes exactly what the untimed reference computes, and
// corners and flow come from the whole array; without it the run says the
// input is larger than the IPs. The DAVIS346 size gives the as-built
// geometry (the golden tests pin that it changes nothing).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "common/event.h"
#include "io/event_stream.h"
#include "reference/slice_geometry.h"
#include "tests/support/run_tool.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {


// Two boxes on a 1280x720 sensor: one beyond the as-built 512x512 slice.
const char* kScene = R"(name = "hd_boxes"
description = "two boxes on a 1280x720 sensor, one far beyond 512x512"
[sensor]
width = 1280
height = 720
[scene]
kind = "shapes"
duration_s = 0.4
background = 0.25
[[scene.shape]]
type = "rect"
position = [900.0, 560.0]
size = [60.0, 50.0]
velocity_pps = [200.0, 0.0]
intensity = 0.9
[[scene.shape]]
type = "rect"
position = [150.0, 100.0]
size = [60.0, 50.0]
velocity_pps = [0.0, 200.0]
intensity = 0.8
[dvs]
seed = 3
)";

struct Scene {
  fs::path dir, events;
  Scene() {
    dir = fs::temp_directory_path() / ("edflow_sensor_size_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "scene.toml") << kScene;
    events = dir / "hd.csv";
    const auto synth = edflow::test::run_tool("synth " + (dir / "scene.toml").string() + " -o " + events.string());
    EXPECT_EQ(synth.code, 0) << synth.text;
  }
  ~Scene() { fs::remove_all(dir); }
};

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

bool has_finding(const json& report, const std::string& code) {
  for (const auto& f : report["findings"])
    if (f["code"] == code) return true;
  return false;
}

}  // namespace

TEST(SliceGeometry, SensorSizesGiveTheArraysTheHardwareWouldHave) {
  using edflow::ref::SliceGeometry;
  const SliceGeometry davis = SliceGeometry::for_sensor(346, 260);
  EXPECT_EQ(davis, SliceGeometry{});  // the as-built 512x512, 10-bit addresses
  EXPECT_EQ(davis.words(0), 8192);    // the 13-bit clear counter's period
  const SliceGeometry hd = SliceGeometry::for_sensor(1280, 720);
  EXPECT_EQ(hd.width(), 2048);
  EXPECT_EQ(hd.height(), 1024);
  EXPECT_EQ(hd.address_bits, 12);
  EXPECT_EQ(hd.words_per_column(2), 8);
  EXPECT_EQ(SliceGeometry::for_sensor(64, 64).width(2), 32);  // at least one word at scale 2
  EXPECT_THROW(edflow::ref::parse_sensor_size("1280x", "--sensor"), std::invalid_argument);
  EXPECT_THROW(edflow::ref::parse_sensor_size("1280x720p", "--sensor"), std::invalid_argument);
  EXPECT_EQ(edflow::ref::parse_sensor_size("640x480", "--sensor").height, 480);
}

TEST(SensorSize, RebuiltIpsMatchTheReferenceAndSeeTheWholeArray) {
  Scene s;
  const fs::path timed = s.dir / "timed.rows", untimed = s.dir / "untimed.rows";
  const json report = edflow::test::run_edflow("--sensor 1280x720 --input " + s.events.string() +
                                               " --rows " + timed.string());
  ASSERT_FALSE(report.is_discarded());
  const auto golden =
      edflow::test::run_tool("golden --sensor 1280x720 --input " + s.events.string() + " --out " + untimed.string());
  ASSERT_EQ(golden.code, 0) << golden.text;
  const auto rows = lines_of(timed);
  ASSERT_EQ(rows, lines_of(untimed)) << "timed and untimed differ at 1280x720";
  EXPECT_FALSE(has_finding(report, "platform.sensor_larger_than_ip"));
  EXPECT_FALSE(has_finding(report, "abmof.write_out_of_range"));
  EXPECT_FALSE(has_finding(report, "sfast.write_out_of_range"));

  // Corners and valid flow vectors from the box beyond x = 512, y = 512.
  auto reader = edflow::io::open_reader(s.events.string());
  std::vector<edflow::Event> ev, buf(4096);
  while (size_t n = reader->read(buf)) ev.insert(ev.end(), buf.begin(), buf.begin() + static_cast<long>(n));
  ASSERT_EQ(rows.size(), ev.size() + 1);
  size_t far_corners = 0, far_flow = 0;
  for (size_t i = 0; i < ev.size(); ++i) {
    if (ev[i].x < 800 || ev[i].y < 512) continue;
    const std::string& r = rows[i + 1];  // i,sfast_corner,abmof_word,rotation,valid,ofx,ofy
    const auto c1 = r.find(','), c2 = r.find(',', c1 + 1);
    far_corners += r.compare(c1 + 1, 1, "1") == 0;
    size_t c = c2;
    for (int k = 0; k < 2; ++k) c = r.find(',', c + 1);
    far_flow += r.compare(c + 1, 1, "1") == 0;
  }
  EXPECT_GT(far_corners, 100u);
  EXPECT_GT(far_flow, 100u);
}

TEST(SensorSize, WithoutSensorTheRunSaysTheInputIsLargerThanTheIps) {
  Scene s;
  const json report = edflow::test::run_edflow("--input " + s.events.string());
  ASSERT_FALSE(report.is_discarded());
  EXPECT_TRUE(has_finding(report, "platform.sensor_larger_than_ip"));
  EXPECT_TRUE(has_finding(report, "abmof.write_out_of_range"));
}

TEST(SensorSize, BadSensorOptionIsAClearError) {
  const auto r = edflow::test::run_tool("run --quiet --sensor 1280by720 --generate random");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.text.find("--sensor: '1280by720' is not WIDTHxHEIGHT"), std::string::npos) << r.text;
}
