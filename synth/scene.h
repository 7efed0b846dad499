// A synthetic scene: what the sensor sees at any time, and the exact motion
// of what it sees. The DVS emulator only needs these four questions answered,
// so new scenes stay small and the ground truth cannot drift from the images.
#pragma once
#include <string>

#include <opencv2/core.hpp>

namespace edflow::synth {

// Image-plane velocity in pixels per second (x right, y down, as the sensor).
struct Velocity {
  double vx = 0;
  double vy = 0;
};

class Scene {
 public:
  virtual ~Scene() = default;
  virtual std::string kind() const = 0;
  virtual cv::Size size() const = 0;
  virtual double duration_s() const = 0;
  // Linear intensity, CV_32F, every value > 0, at time t (seconds); pixel
  // (x, y) is out.at<float>(y, x) with its centre at integer coordinates.
  virtual void render(double t_s, cv::Mat& out) const = 0;
  // The exact velocity of the scene point imaged at pixel (x, y) at t.
  virtual Velocity flow(int x, int y, double t_s) const = 0;
  // An upper bound of the speed anywhere in the image at t: the emulator
  // picks its frame step from it so no edge moves more than a fraction of
  // a pixel between rendered frames.
  virtual double max_speed_pps(double t_s) const = 0;
};

// Antialiased coverage of a pixel by a shape, from the signed distance of
// the pixel centre to the shape's outline (negative inside): a 1-px linear
// ramp, so coverage (and the intensity) varies continuously with sub-pixel
// motion and the emulator's timestamp interpolation stays meaningful.
inline double coverage_from_distance(double signed_distance_px) {
  const double c = 0.5 - signed_distance_px;
  return c < 0 ? 0 : (c > 1 ? 1 : c);
}

}  // namespace edflow::synth
