// IMU ground truth (issue 24): the rotational flow equations against an
// independent projection of rotated scene points, the camera's axis and
// sign conventions (jAER's: pan right moves the image left, tilt up moves
// it down, a clockwise roll turns it anticlockwise), the units (deg/s to
// rad/s, lens mm over pixel um), interpolation, interval means and bias.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "metrics/imu_flow.h"
#include "synth/rotation.h"

namespace edflow::metrics {
namespace {

// Where the scene point seen at (x, y) at t = 0 appears at t: the camera
// turned by R = exp([w] t) (camera to world), so P_c(t) = R^T P_c(0).
std::array<double, 2> reproject(const Intrinsics& k, const Rate& w, double x, double y, double t) {
  const double depth = 3.7;  // any: a pure rotation does not see depth
  const double p[3] = {(x - k.cx) / k.f_px * depth, (y - k.cy) / k.f_px * depth, depth};
  const synth::Mat3 r = synth::turn(w, t);  // independent of rotational_flow
  double q[3] = {0, 0, 0};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) q[i] += r[j][i] * p[j];
  return {k.cx + k.f_px * q[0] / q[2], k.cy + k.f_px * q[1] / q[2]};
}

TEST(ImuFlow, EquationsMatchTheMotionOfRotatedScenePoints) {
  const Intrinsics k{243.24, 172.5, 129.5};
  for (const Rate& w : {Rate{0.3, 0, 0}, Rate{0, -0.5, 0}, Rate{0, 0, 0.8}, Rate{0.2, -0.4, 0.6}})
    for (const auto& [x, y] : {std::pair{172.5, 129.5}, {10.0, 20.0}, {340.0, 250.0}, {300.0, 5.0}}) {
      const double dt = 1e-5;
      const auto a = reproject(k, w, x, y, -dt), b = reproject(k, w, x, y, dt);
      const synth::Velocity v = synth::rotational_flow(k, w, x, y);
      EXPECT_NEAR(v.vx, (b[0] - a[0]) / (2 * dt), 1e-3 * (1 + std::abs(v.vx))) << x << "," << y;
      EXPECT_NEAR(v.vy, (b[1] - a[1]) / (2 * dt), 1e-3 * (1 + std::abs(v.vy))) << x << "," << y;
    }
}

ImuSample gyro(int64_t t, float x, float y, float z) {
  ImuSample s;
  s.t_us = t;
  s.gyro_dps = {x, y, z};
  return s;
}

// A jAER AEDAT 2.0 DAVIS346 recording: raw MPU-6150 axes, tilt = -gx,
// pan = +gy, roll = -gz (jAER IMUSample's getters).
TEST(ImuFlow, JaerAxesSignsAndUnits) {
  const ImuCameraConfig cfg = ImuCameraConfig::for_format("aedat2");
  const double f = 4.5e-3 / 18.5e-6, rad = 10 * std::numbers::pi / 180;  // 243.24 px, 10 deg/s
  const double cx = 172.5, cy = 129.5;
  auto flow = [&](float gx, float gy, float gz, double x, double y) {
    const std::vector<ImuSample> s{gyro(0, gx, gy, gz), gyro(1000, gx, gy, gz)};
    return *ImuFlowField(s, cfg, 346, 260).flow_at(x, y, 500);
  };
  // Pan right (+gy): the image moves left at f * w px/s.
  auto pan = flow(0, 10, 0, cx, cy);
  EXPECT_NEAR(pan.vx, -f * rad, 1e-9);
  EXPECT_NEAR(pan.vy, 0, 1e-9);
  // Tilt up (-gx raw): the image moves down (+y: rows run downwards).
  auto tilt = flow(-10, 0, 0, cx, cy);
  EXPECT_NEAR(tilt.vy, f * rad, 1e-9);
  EXPECT_NEAR(tilt.vx, 0, 1e-9);
  // Clockwise roll (-gz raw): the image turns anticlockwise; a point right
  // of the centre moves up, one below it moves right; the centre stays.
  EXPECT_NEAR(flow(0, 0, -10, cx + 100, cy).vy, -100 * rad, 1e-9);
  EXPECT_NEAR(flow(0, 0, -10, cx, cy + 100).vx, 100 * rad, 1e-9);
  EXPECT_NEAR(std::hypot(flow(0, 0, -10, cx, cy).vx, flow(0, 0, -10, cx, cy).vy), 0, 1e-12);
  // DV's AEDAT 4.0 stores the camera-view values: no flips.
  const std::vector<ImuSample> s{gyro(0, 10, 0, 0), gyro(1000, 10, 0, 0)};
  EXPECT_NEAR(ImuFlowField(s, ImuCameraConfig::for_format("aedat4"), 346, 260).flow_at(cx, cy, 0)->vy, f * rad,
              1e-9);
}

TEST(ImuFlow, InterpolationIntervalMeanStillBiasAndParameters) {
  ImuCameraConfig cfg;
  const double rad = std::numbers::pi / 180;
  std::vector<ImuSample> s{gyro(0, 0, 0, 0), gyro(1000, 0, 10, 0), gyro(2000, 0, 10, 0)};
  ImuFlowField f(s, cfg, 346, 260);
  EXPECT_NEAR((*f.rate_at(500))[1], 5 * rad, 1e-12);
  EXPECT_NEAR((*f.mean_rate(0, 1000))[1], 5 * rad, 1e-12);
  EXPECT_NEAR((*f.mean_rate(0, 500))[1], 2.5 * rad, 1e-12);
  EXPECT_NEAR((*f.mean_rate(500, 2000))[1], (0.5 * 7.5 + 1.0 * 10) / 1.5 * rad, 1e-12);
  EXPECT_FALSE(f.rate_at(2001));
  EXPECT_FALSE(f.mean_rate(-1, 100));
  // Bias from a still start: 1 deg/s on y for the first 1000 us.
  std::vector<ImuSample> b{gyro(0, 0, 1, 0), gyro(500, 0, 1, 0), gyro(1000, 0, 11, 0), gyro(2000, 0, 11, 0)};
  ASSERT_TRUE(set_imu_parameter(cfg, "imu.still_us=1000"));
  ImuFlowField fb(b, cfg, 346, 260);
  EXPECT_NEAR(fb.bias_dps()[1], 1, 1e-12);
  EXPECT_NEAR((*fb.rate_at(1500))[1], 10 * rad, 1e-12);
  // Intrinsics: a calibration's focal length and principal point win.
  ASSERT_TRUE(set_imu_parameter(cfg, "imu.focal_px=300"));
  ASSERT_TRUE(set_imu_parameter(cfg, "imu.cx=100"));
  EXPECT_DOUBLE_EQ(intrinsics(cfg, 346, 260).f_px, 300);
  EXPECT_DOUBLE_EQ(intrinsics(cfg, 346, 260).cx, 100);
  EXPECT_DOUBLE_EQ(intrinsics(cfg, 346, 260).cy, 129.5);
  EXPECT_FALSE(set_imu_parameter(cfg, "abmof.scales=2"));
  EXPECT_THROW(set_imu_parameter(cfg, "imu.axis_x=0"), std::invalid_argument);
  EXPECT_THROW(set_imu_parameter(cfg, "imu.lens_mm=-1"), std::invalid_argument);
  EXPECT_THROW(set_imu_parameter(cfg, "imu.nothing=1"), std::invalid_argument);
  EXPECT_THROW(ImuFlowField(std::vector<ImuSample>{gyro(0, 0, 0, 0)}, cfg, 346, 260), std::invalid_argument);
}

}  // namespace
}  // namespace edflow::metrics
