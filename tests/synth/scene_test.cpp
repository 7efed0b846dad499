// Scenes, their ground truth, the strict scene-spec loader and the
// ground-truth file format.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "synth/ground_truth.h"
#include "synth/rotating_scene.h"
#include "synth/scene_spec.h"
#include "synth/texture_scene.h"

namespace edflow::synth {
namespace {

TEST(TextureScene, TranslatesByExactlyVelocityTimesTime) {
  TextureParams p;
  p.size = {40, 30};
  p.velocity = {100, 50};
  p.tile_px = 64;
  TextureScene s(p);
  cv::Mat a, b;
  s.render(0.0, a);
  s.render(0.1, b);  // shifted by (10, 5) px, an integer: no interpolation
  for (int y = 5; y < 30; ++y)
    for (int x = 10; x < 40; ++x) ASSERT_NEAR(b.at<float>(y, x), a.at<float>(y - 5, x - 10), 1e-5);
  s.render(1.28, b);  // two tiles in x, one in y: periodic, no seam
  EXPECT_LT(cv::norm(a, b, cv::NORM_INF), 1e-5);
  double mn, mx;
  cv::minMaxLoc(a, &mn, &mx);
  EXPECT_GE(mn, p.intensity_min - 1e-6);
  EXPECT_LE(mx, p.intensity_max + 1e-6);
  EXPECT_EQ(s.flow(3, 4, 0.7).vx, 100);
}

TEST(RotatingScene, SpeedRampsOverTwoDecadesAndFlowIsRigidRotation) {
  RotatingParams p;
  p.radius_px = 80;
  p.speed_start_pps = 30;
  p.speed_end_pps = 3000;
  p.duration_s = 10;
  RotatingScene s(p);
  EXPECT_NEAR(s.speed_pps(0), 30, 1e-9);
  EXPECT_NEAR(s.speed_pps(5), 300, 1e-6);  // log-uniform: the geometric mean halfway
  EXPECT_NEAR(s.speed_pps(10), 3000, 1e-6);
  // The angle is the integral of omega: compare with a numerical integral.
  double a = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) a += s.omega((i + 0.5) * 7.0 / n) * 7.0 / n;
  EXPECT_NEAR(s.angle(7.0), a, 1e-6 * a);
  // The dot centre is imaged where the flow at radius 80 has magnitude speed.
  const double t = 3.0, ang = s.angle(t);
  const int x = static_cast<int>(std::lround(173 + 80 * std::cos(ang)));
  const int y = static_cast<int>(std::lround(130 + 80 * std::sin(ang)));
  const Velocity v = s.flow(x, y, t);
  const double r = std::hypot(x - 173.0, y - 130.0);
  EXPECT_NEAR(std::hypot(v.vx, v.vy), s.omega(t) * r, 1e-9);
  EXPECT_NEAR(v.vx * (x - 173.0) + v.vy * (y - 130.0), 0, 1e-6);  // tangential
  cv::Mat img;
  s.render(t, img);
  EXPECT_FLOAT_EQ(img.at<float>(y, x), 1.0f);  // the dot is there
  EXPECT_FLOAT_EQ(img.at<float>(130, 173), 0.2f);  // the centre is background
}

TomlFile parse(const std::string& text) { return TomlFile::parse_text(text, "mem"); }

const char* kMinimal = R"(
name = "t"
[scene]
kind = "translating_texture"
duration_s = 0.1
velocity_pps = [90.5, 0]
)";

TEST(SceneSpec, LoadsAMinimalSpecWithDefaults) {
  SceneSpec s = parse_scene_spec(parse(kMinimal));
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.scene->kind(), "translating_texture");
  EXPECT_EQ(s.scene->size(), cv::Size(346, 260));
  EXPECT_DOUBLE_EQ(s.scene->flow(0, 0, 0).vx, 90.5);
  EXPECT_DOUBLE_EQ(s.dvs.contrast_on, DvsParams{}.contrast_on);
}

void expect_error(const std::string& text, const std::string& fragment) {
  try {
    parse_scene_spec(parse(text));
    ADD_FAILURE() << "no error for: " << text;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(SceneSpec, UnknownKeysAreErrorsThatNameTheKey) {
  expect_error(std::string(kMinimal) + "velocty = 3\n", "'scene.velocty': unknown key");
  expect_error(std::string(kMinimal) + "[dvs]\ncontrast = 0.3\n", "'dvs.contrast': unknown key");
  expect_error(std::string("colour = 1\n") + kMinimal, "'colour': unknown key");
}

TEST(SceneSpec, WrongValuesAreErrorsThatNameTheKey) {
  expect_error(R"(name = "t"
[scene]
kind = "spiral"
duration_s = 1
)", "'scene.kind'");
  expect_error(std::string(kMinimal) + "[dvs]\ncontrast_on = -0.1\n", "'dvs.contrast_on': must be > 0");
  expect_error(R"(name = "t"
[scene]
kind = "translating_texture"
duration_s = 1
)", "'scene.velocity_pps': missing");
  expect_error(R"(name = "t"
[scene]
kind = "shapes"
duration_s = 1
[[scene.shape]]
type = "rect"
position = [10, 10]
velocity_pps = [1, 0]
intensity = 1
size = [4, 4]
sides = 4
)", "'scene.shape[0].sides': unknown key");
}

TEST(SceneSpec, EveryShippedScenarioLoads) {
  int n = 0;
  for (const auto& f : std::filesystem::directory_iterator(EDFLOW_SCENARIOS_DIR)) {
    if (f.path().extension() != ".toml") continue;
    SCOPED_TRACE(f.path().string());
    SceneSpec s = load_scene_spec(f.path().string());
    EXPECT_FALSE(s.name.empty());
    EXPECT_GT(s.scene->duration_s(), 0);
    ++n;
  }
  EXPECT_GE(n, 4);
}

TEST(GroundTruthFile, RoundTripsAndRejectsMalformedRows) {
  const auto dir = std::filesystem::temp_directory_path() / ("edflow_synth_gt_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "a.gt.csv").string();
  EXPECT_EQ(ground_truth_path_for((dir / "a.aedat").string()), path);
  std::vector<SynthEvent> in = {{Event{5, 1, 2, 1}, 90.5f, -3.25f, EventKind::Signal},
                                {Event{7, 345, 259, 0}, 0.0f, 12345.5f, EventKind::HotPixel}};
  {
    GroundTruthWriter w(path);
    w.write(in);
    w.close();
  }
  GroundTruthReader r(path);
  SynthEvent e;
  for (const auto& want : in) {
    ASSERT_TRUE(r.next(e));
    EXPECT_EQ(e.ev, want.ev);
    EXPECT_FLOAT_EQ(e.vx_pps, want.vx_pps);
    EXPECT_FLOAT_EQ(e.vy_pps, want.vy_pps);
    EXPECT_EQ(e.kind, want.kind);
  }
  EXPECT_FALSE(r.next(e));
  {
    std::ofstream f(path, std::ios::app);
    f << "9,1,x,0,0,0,0\n";
  }
  GroundTruthReader bad(path);
  bad.next(e), bad.next(e);
  EXPECT_THROW(bad.next(e), std::runtime_error);
}

}  // namespace
}  // namespace edflow::synth
