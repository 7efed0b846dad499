// A camera turning on the spot in front of a distant textured wall: the
// scene of DVSFLOW16's IMU ground truth, with the rotation known exactly.
// The camera's angular velocity (its own frame, synth/rotational_flow.h) is
// w(t) = rate + amplitude * sin(2 pi t / period); its orientation R(t) is
// integrated from w in steps of 10 us (exact for a constant rate; for a
// varying one, each step turns by w at its midpoint). The wall is a
// periodic random texture on the plane Z = 1 of the starting camera frame,
// one texel per pixel at the image centre. flow() is rotational_flow at
// w(t) and gyro_trace() the rates an ideal gyro on the camera axes would
// report (deg/s, DV's camera-view axes: imu.axis_* = 1, 2, 3).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "common/imu_sample.h"
#include "synth/rotation.h"
#include "synth/rotational_flow.h"
#include "synth/texture_scene.h"

namespace edflow::synth {

struct CameraRotationParams {
  cv::Size size{346, 260};
  double duration_s = 0.5;
  double focal_px = 4.5e-3 / 18.5e-6;  // DAVIS346 with a 4.5 mm lens
  std::array<double, 3> rate_dps{0, 20, 0};  // constant part (tilt, pan, roll)
  std::array<double, 3> amplitude_dps{0, 0, 0};
  double period_s = 1.0;
  TextureParams texture;  // feature size, intensities, tile, seed (velocity unused)
};

class CameraRotationScene : public Scene {
 public:
  explicit CameraRotationScene(const CameraRotationParams& p);
  std::string kind() const override { return "camera_rotation"; }
  cv::Size size() const override { return p_.size; }
  double duration_s() const override { return p_.duration_s; }
  void render(double t_s, cv::Mat& out) const override;
  Velocity flow(int x, int y, double t_s) const override;
  double max_speed_pps(double t_s) const override;

  std::array<double, 3> rate_rad_s(double t_s) const;
  // An ideal gyro sampled at rate_hz over the scene (and one sample past it).
  std::vector<ImuSample> gyro_trace(double rate_hz) const;
  const PinholeIntrinsics& intrinsics() const { return k_; }

 private:
  Mat3 orientation(double t_s) const;  // camera to wall frame

  CameraRotationParams p_;
  PinholeIntrinsics k_;
  cv::Mat tile_;
  std::vector<Mat3> steps_;  // R at every 10 us
};

}  // namespace edflow::synth
