// Convex polygons and discs translating over a plain background: moving
// edges (a polygon larger than the field of view), corners (squares,
// triangles) and shapes, each with its own velocity. Corner-rich versions
// are where SFAST should help ABMOF (thesis §6.5.1-6.5.2, Table 6.3).
#pragma once
#include <array>
#include <vector>

#include "synth/scene.h"

namespace edflow::synth {

struct Shape {
  // Convex polygon vertices relative to the position, in order (either
  // winding); empty for a disc.
  std::vector<std::array<double, 2>> vertices;
  double disc_radius_px = 0;  // > 0 for a disc
  double x0 = 0, y0 = 0;      // position at t = 0
  Velocity velocity;          // px/s
  double intensity = 1.0;     // linear intensity
};

struct ShapesParams {
  cv::Size size{346, 260};
  double duration_s = 1.0;
  double background = 0.2;
  std::vector<Shape> shapes;  // drawn in order: later shapes cover earlier ones
};

class ShapesScene : public Scene {
 public:
  explicit ShapesScene(ShapesParams p);
  std::string kind() const override { return "shapes"; }
  cv::Size size() const override { return p_.size; }
  double duration_s() const override { return p_.duration_s; }
  void render(double t_s, cv::Mat& out) const override;
  // The velocity of the topmost shape whose outline is within 1 px of the
  // pixel (events only happen where coverage changes); 0 on the background.
  Velocity flow(int x, int y, double t_s) const override;
  double max_speed_pps(double) const override { return max_speed_; }

 private:
  // Signed distance of point (x, y) to shape i at time t (negative inside).
  double signed_distance(size_t i, double x, double y, double t_s) const;

  struct Edge {
    double nx, ny, c;  // outward unit normal; inside where nx*x + ny*y - c < 0
  };
  ShapesParams p_;
  std::vector<std::vector<Edge>> edges_;  // per shape, relative to its position
  double max_speed_ = 0;
};

}  // namespace edflow::synth
