#include "metrics/imu_flow.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace edflow::metrics {

namespace {

std::array<double, 3> still_bias(std::span<const ImuSample> samples, int64_t still_us) {
  std::array<double, 3> sum{};
  size_t n = 0;
  for (const ImuSample& s : samples) {
    if (s.t_us >= samples.front().t_us + still_us) break;
    for (size_t i = 0; i < 3; ++i) sum[i] += s.gyro_dps[i];
    ++n;
  }
  if (n == 0) throw std::invalid_argument("imu.still_us: no IMU sample in the still segment");
  for (double& v : sum) v /= double(n);
  return sum;
}

}  // namespace

ImuFlowField::ImuFlowField(std::span<const ImuSample> samples, const ImuCameraConfig& cfg, int width,
                           int height)
    : k_(metrics::intrinsics(cfg, width, height)) {
  if (samples.size() < 2)
    throw std::invalid_argument("IMU ground truth: the input has " + std::to_string(samples.size()) +
                                " IMU samples, at least 2 are needed");
  bias_ = cfg.still_us > 0 ? still_bias(samples, cfg.still_us)
                           : std::array<double, 3>{cfg.bias_x, cfg.bias_y, cfg.bias_z};
  for (size_t i = 0; i < samples.size(); ++i) {
    const double t = double(samples[i].t_us - cfg.offset_us);
    if (!t_.empty() && t < t_.back())
      throw std::invalid_argument("IMU ground truth: sample " + std::to_string(i) + " at " +
                                  std::to_string(samples[i].t_us) + " us goes back in time");
    t_.push_back(t);
    w_.push_back(camera_rate_rad_s(cfg, bias_, samples[i]));
    Rate c{};
    if (i > 0)
      for (size_t a = 0; a < 3; ++a)
        c[a] = cum_.back()[a] + 0.5 * (w_[i][a] + w_[i - 1][a]) * (t_[i] - t_[i - 1]);
    cum_.push_back(c);
  }
}

std::optional<Rate> ImuFlowField::rate_at(double t) const {
  if (t < t_.front() || t > t_.back()) return std::nullopt;
  const size_t hi = std::max<size_t>(1, size_t(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()));
  const size_t i = std::min(hi, t_.size() - 1) - 1;
  const double span = t_[i + 1] - t_[i], a = span > 0 ? (t - t_[i]) / span : 0;
  Rate w{};
  for (size_t k = 0; k < 3; ++k) w[k] = w_[i][k] + a * (w_[i + 1][k] - w_[i][k]);
  return w;
}

Rate ImuFlowField::integral_to(double t) const {
  const size_t hi = std::max<size_t>(1, size_t(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()));
  const size_t i = std::min(hi, t_.size() - 1) - 1;
  const Rate w = *rate_at(t);
  Rate c{};
  for (size_t k = 0; k < 3; ++k) c[k] = cum_[i][k] + 0.5 * (w_[i][k] + w[k]) * (t - t_[i]);
  return c;
}

std::optional<Rate> ImuFlowField::mean_rate(double t0, double t1) const {
  if (!(t1 > t0)) return rate_at(t0);
  if (t0 < t_.front() || t1 > t_.back()) return std::nullopt;
  const Rate a = integral_to(t0), b = integral_to(t1);
  Rate w{};
  for (size_t k = 0; k < 3; ++k) w[k] = (b[k] - a[k]) / (t1 - t0);
  return w;
}

std::optional<synth::Velocity> ImuFlowField::flow_at(double x, double y, double t_us) const {
  const auto w = rate_at(t_us);
  if (!w) return std::nullopt;
  return synth::rotational_flow(k_, *w, x, y);
}

std::optional<synth::Velocity> ImuFlowField::flow_over(double x, double y, double t0_us, double t1_us) const {
  const auto w = mean_rate(t0_us, t1_us);
  if (!w) return std::nullopt;
  return synth::rotational_flow(k_, *w, x, y);
}

}  // namespace edflow::metrics
