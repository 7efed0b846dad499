#include "synth/rotating_scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace edflow::synth {

RotatingScene::RotatingScene(const RotatingParams& p) : p_(p) {
  if (p_.speed_start_pps <= 0 || p_.speed_end_pps <= 0 || p_.radius_px <= 0 || p_.duration_s <= 0)
    throw std::invalid_argument("rotating scene: speeds, radius and duration must be > 0");
  growth_ = p_.speed_end_pps / p_.speed_start_pps;
}

double RotatingScene::omega(double t_s) const {
  return p_.speed_start_pps / p_.radius_px * std::pow(growth_, t_s / p_.duration_s);
}

double RotatingScene::angle(double t_s) const {
  const double w0 = p_.speed_start_pps / p_.radius_px;
  const double lg = std::log(growth_);
  if (std::abs(lg) < 1e-12) return w0 * t_s;
  return w0 * p_.duration_s / lg * (std::pow(growth_, t_s / p_.duration_s) - 1);
}

// Rigid rotation: every scene point moves with omega x (p - c). In image
// coordinates (y down) an increasing angle moves (cos a, sin a) towards
// (-sin a, cos a), hence v = omega * (-(y - cy), x - cx).
Velocity RotatingScene::flow(int x, int y, double t_s) const {
  const double w = omega(t_s);
  return {-w * (y - p_.center_y), w * (x - p_.center_x)};
}

double RotatingScene::max_speed_pps(double t_s) const {
  const double reach = p_.shape == RotatingShape::Dot ? p_.radius_px + p_.dot_radius_px + 1
                                                      : p_.radius_px + 1;
  return omega(t_s) * reach;
}

void RotatingScene::render(double t_s, cv::Mat& out) const {
  out.create(p_.size, CV_32F);
  out.setTo(p_.background);
  const double a = angle(t_s), ca = std::cos(a), sa = std::sin(a);
  const double fg = p_.foreground, bg = p_.background;
  // Only pixels near the dot (or within the bar's reach) can differ from
  // the background.
  const double dx0 = p_.center_x + p_.radius_px * ca, dy0 = p_.center_y + p_.radius_px * sa;
  const bool dot = p_.shape == RotatingShape::Dot;
  const double cx = dot ? dx0 : p_.center_x, cy = dot ? dy0 : p_.center_y;
  const double reach = (dot ? p_.dot_radius_px : p_.radius_px + p_.bar_width_px) + 2;
  const int x0 = std::max(0, static_cast<int>(std::floor(cx - reach)));
  const int x1 = std::min(p_.size.width - 1, static_cast<int>(std::ceil(cx + reach)));
  const int y0 = std::max(0, static_cast<int>(std::floor(cy - reach)));
  const int y1 = std::min(p_.size.height - 1, static_cast<int>(std::ceil(cy + reach)));
  for (int y = y0; y <= y1; ++y) {
    float* o = out.ptr<float>(y);
    for (int x = x0; x <= x1; ++x) {
      double sd;
      if (dot) {
        sd = std::hypot(x - dx0, y - dy0) - p_.dot_radius_px;
      } else {
        // Distance to the segment from -radius to +radius along (ca, sa).
        const double rx = x - p_.center_x, ry = y - p_.center_y;
        const double along = std::clamp(rx * ca + ry * sa, -p_.radius_px, p_.radius_px);
        sd = std::hypot(rx - along * ca, ry - along * sa) - p_.bar_width_px / 2;
      }
      const double c = coverage_from_distance(sd);
      o[x] = static_cast<float>(bg + (fg - bg) * c);
    }
  }
}

}  // namespace edflow::synth
