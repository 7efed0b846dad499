// IMU ground truth (DVSFLOW16, Rueckauer and Delbruck 2016): under a pure
// camera rotation the optical flow at a pixel depends only on the angular
// velocity and the pixel's position, not on the scene's depth
// (synth/rotational_flow.h has the equations). The gyro is linearly
// interpolated between its samples; the rate averaged over an interval is
// the exact mean of that interpolation.
#pragma once
#include <array>
#include <optional>
#include <span>
#include <vector>

#include "common/imu_sample.h"
#include "metrics/imu_camera.h"
#include "synth/rotational_flow.h"

namespace edflow::metrics {

using Rate = std::array<double, 3>;  // camera angular velocity, rad/s

class ImuFlowField {
 public:
  // samples in time order (throws std::invalid_argument if not, if there
  // are fewer than 2, or if imu.still_us covers no sample).
  ImuFlowField(std::span<const ImuSample> samples, const ImuCameraConfig& cfg, int width, int height);

  // The camera rate at event time t (nullopt outside the IMU's span).
  std::optional<Rate> rate_at(double t_us) const;
  // Its mean over [t0, t1] (the rate at t0 when t1 <= t0).
  std::optional<Rate> mean_rate(double t0_us, double t1_us) const;

  std::optional<synth::Velocity> flow_at(double x, double y, double t_us) const;
  std::optional<synth::Velocity> flow_over(double x, double y, double t0_us, double t1_us) const;

  const Intrinsics& intrinsics() const { return k_; }
  const std::array<double, 3>& bias_dps() const { return bias_; }
  double first_us() const { return t_.front(); }
  double last_us() const { return t_.back(); }

 private:
  Rate integral_to(double t_us) const;  // of the rate from the first sample; t inside the span

  Intrinsics k_;
  std::array<double, 3> bias_{};
  std::vector<double> t_;    // sample times on the events' clock, us
  std::vector<Rate> w_;      // camera rate at each
  std::vector<Rate> cum_;    // integral of w from t_[0] to t_[i], rad/s * us
};

}  // namespace edflow::metrics
