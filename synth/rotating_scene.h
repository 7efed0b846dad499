// A dot (or a bar) rotating about a centre with an angular speed that ramps
// exponentially, so the image speed sweeps two decades in log-uniform time:
// the rotating-dot experiment of thesis §6.5.3 (Fig. 6.18, Fig. 6.19).
#pragma once
#include "synth/scene.h"

namespace edflow::synth {

enum class RotatingShape { Dot, Bar };

struct RotatingParams {
  cv::Size size{346, 260};
  double duration_s = 10.0;
  RotatingShape shape = RotatingShape::Dot;
  double center_x = 173, center_y = 130;
  double radius_px = 80;        // dot: orbit radius; bar: half length (to the tip)
  double dot_radius_px = 8;     // dot only
  double bar_width_px = 6;      // bar only
  double speed_start_pps = 30;  // speed at radius_px at t = 0
  double speed_end_pps = 3000;  // at t = duration_s
  double foreground = 1.0;      // linear intensity of the dot or bar
  double background = 0.2;
};

class RotatingScene : public Scene {
 public:
  explicit RotatingScene(const RotatingParams& p);
  std::string kind() const override { return "rotating"; }
  cv::Size size() const override { return p_.size; }
  double duration_s() const override { return p_.duration_s; }
  void render(double t_s, cv::Mat& out) const override;
  Velocity flow(int x, int y, double t_s) const override;
  double max_speed_pps(double t_s) const override;

  // Angular speed (rad/s) and angle (rad) at t: omega = omega0 * g^(t/T),
  // angle = its integral from 0.
  double omega(double t_s) const;
  double angle(double t_s) const;
  // Image speed at radius_px (the dot centre or the bar tip), px/s.
  double speed_pps(double t_s) const { return omega(t_s) * p_.radius_px; }

 private:
  RotatingParams p_;
  double growth_ = 1;  // speed_end / speed_start
};

}  // namespace edflow::synth
