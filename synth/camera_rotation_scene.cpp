#include "synth/camera_rotation_scene.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace edflow::synth {

namespace {

constexpr double kStepS = 10e-6;  // orientation integration step
constexpr double kRad = std::numbers::pi / 180;

Mat3 multiply(const Mat3& a, const Mat3& b) {
  Mat3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}

}  // namespace

CameraRotationScene::CameraRotationScene(const CameraRotationParams& p)
    : p_(p), k_{p.focal_px, (p.size.width - 1) / 2.0, (p.size.height - 1) / 2.0}, tile_(periodic_texture(p.texture)) {
  if (!(p_.focal_px > 0)) throw std::invalid_argument("camera_rotation: focal_px must be > 0");
  if (!(p_.period_s > 0)) throw std::invalid_argument("camera_rotation: period_s must be > 0");
  // R(t + h) = R(t) exp([w(t + h/2)] h): the camera turns in its own frame.
  const auto n = static_cast<size_t>(std::ceil(p_.duration_s / kStepS)) + 2;
  steps_.reserve(n);
  steps_.push_back(turn({0, 0, 0}, 0));
  for (size_t i = 1; i < n; ++i)
    steps_.push_back(multiply(steps_.back(), turn(rate_rad_s((double(i) - 0.5) * kStepS), kStepS)));
}

std::array<double, 3> CameraRotationScene::rate_rad_s(double t_s) const {
  const double s = std::sin(2 * std::numbers::pi * t_s / p_.period_s);
  return {(p_.rate_dps[0] + p_.amplitude_dps[0] * s) * kRad, (p_.rate_dps[1] + p_.amplitude_dps[1] * s) * kRad,
          (p_.rate_dps[2] + p_.amplitude_dps[2] * s) * kRad};
}

Mat3 CameraRotationScene::orientation(double t_s) const {
  const double at = std::max(0.0, t_s) / kStepS;
  const size_t i = std::min(steps_.size() - 1, static_cast<size_t>(at));
  const double rest = t_s - double(i) * kStepS;
  return rest > 0 ? multiply(steps_[i], turn(rate_rad_s(double(i) * kStepS + rest / 2), rest)) : steps_[i];
}

// The ray through pixel (x, y), turned into the wall's frame, meets the
// wall Z = 1 at (X, Y); the texture is sampled there, f texels per unit.
void CameraRotationScene::render(double t_s, cv::Mat& out) const {
  const Mat3 r = orientation(t_s);
  const int n = tile_.rows;
  auto wrap = [n](double v) { return ((static_cast<long>(std::floor(v)) % n) + n) % n; };
  out.create(p_.size, CV_32F);
  for (int y = 0; y < p_.size.height; ++y) {
    float* o = out.ptr<float>(y);
    const double yn = (y - k_.cy) / k_.f_px;
    for (int x = 0; x < p_.size.width; ++x) {
      const double xn = (x - k_.cx) / k_.f_px;
      const double dx = r[0][0] * xn + r[0][1] * yn + r[0][2], dy = r[1][0] * xn + r[1][1] * yn + r[1][2],
                   dz = r[2][0] * xn + r[2][1] * yn + r[2][2];
      const double u = k_.f_px * dx / dz, v = k_.f_px * dy / dz;
      const double fu = u - std::floor(u), fv = v - std::floor(v);
      const long c0 = wrap(u), c1 = wrap(u + 1), r0 = wrap(v), r1 = wrap(v + 1);
      const float* t0 = tile_.ptr<float>(static_cast<int>(r0));
      const float* t1 = tile_.ptr<float>(static_cast<int>(r1));
      const double top = (1 - fu) * t0[c0] + fu * t0[c1], bot = (1 - fu) * t1[c0] + fu * t1[c1];
      o[x] = static_cast<float>((1 - fv) * top + fv * bot);
    }
  }
}

Velocity CameraRotationScene::flow(int x, int y, double t_s) const {
  return rotational_flow(k_, rate_rad_s(t_s), x, y);
}

// |flow| <= |w| f (1 + r^2 + r) with r the largest normalised radius.
double CameraRotationScene::max_speed_pps(double t_s) const {
  const auto w = rate_rad_s(t_s);
  const double r = std::hypot(k_.cx, k_.cy) / k_.f_px;
  return std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]) * k_.f_px * (1 + r * r + r);
}

std::vector<ImuSample> CameraRotationScene::gyro_trace(double rate_hz) const {
  std::vector<ImuSample> out;
  const double dt = 1.0 / rate_hz;
  for (double t = 0; t <= p_.duration_s + dt; t += dt) {
    ImuSample s;
    s.t_us = std::llround(t * 1e6);
    const auto w = rate_rad_s(double(s.t_us) * 1e-6);
    for (size_t i = 0; i < 3; ++i) s.gyro_dps[i] = static_cast<float>(w[i] / kRad);
    s.temperature_c = 25;  // the accelerometer is not modelled (0 g)
    out.push_back(s);
  }
  return out;
}

}  // namespace edflow::synth
