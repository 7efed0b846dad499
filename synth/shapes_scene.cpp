#include "synth/shapes_scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace edflow::synth {

ShapesScene::ShapesScene(ShapesParams p) : p_(std::move(p)) {
  for (const Shape& s : p_.shapes) {
    max_speed_ = std::max(max_speed_, std::hypot(s.velocity.vx, s.velocity.vy));
    std::vector<Edge> edges;
    const size_t n = s.vertices.size();
    if (n == 0 && s.disc_radius_px <= 0)
      throw std::invalid_argument("shape needs vertices or a disc radius");
    if (n > 0 && n < 3) throw std::invalid_argument("polygon needs at least 3 vertices");
    // Winding from the signed area, so normals point outwards either way.
    double area2 = 0;
    for (size_t i = 0; i < n; ++i) {
      const auto& a = s.vertices[i];
      const auto& b = s.vertices[(i + 1) % n];
      area2 += a[0] * b[1] - b[0] * a[1];
    }
    const double sign = area2 > 0 ? 1 : -1;
    for (size_t i = 0; i < n; ++i) {
      const auto& a = s.vertices[i];
      const auto& b = s.vertices[(i + 1) % n];
      const double ex = b[0] - a[0], ey = b[1] - a[1], len = std::hypot(ex, ey);
      if (len <= 0) throw std::invalid_argument("polygon has two equal vertices");
      const double nx = sign * ey / len, ny = -sign * ex / len;
      edges.push_back({nx, ny, nx * a[0] + ny * a[1]});
    }
    edges_.push_back(std::move(edges));
  }
}

// For a convex polygon the largest half-plane distance is the exact signed
// distance inside and along edges, and a close bound near the vertices;
// that keeps corners sharp, which is what corner detectors look for.
double ShapesScene::signed_distance(size_t i, double x, double y, double t_s) const {
  const Shape& s = p_.shapes[i];
  const double px = x - (s.x0 + s.velocity.vx * t_s);
  const double py = y - (s.y0 + s.velocity.vy * t_s);
  if (edges_[i].empty()) return std::hypot(px, py) - s.disc_radius_px;
  double d = -1e300;
  for (const Edge& e : edges_[i]) d = std::max(d, e.nx * px + e.ny * py - e.c);
  return d;
}

// Shape by shape over each shape's bounding box: the same per-pixel
// composition order as a full loop, at a fraction of the cost.
void ShapesScene::render(double t_s, cv::Mat& out) const {
  out.create(p_.size, CV_32F);
  out.setTo(p_.background);
  for (size_t i = 0; i < p_.shapes.size(); ++i) {
    const Shape& s = p_.shapes[i];
    double reach = s.disc_radius_px;
    for (const auto& v : s.vertices) reach = std::max(reach, std::hypot(v[0], v[1]));
    reach += 2;
    const double cx = s.x0 + s.velocity.vx * t_s, cy = s.y0 + s.velocity.vy * t_s;
    const int xa = std::max(0, static_cast<int>(std::floor(cx - reach)));
    const int xb = std::min(p_.size.width - 1, static_cast<int>(std::ceil(cx + reach)));
    const int ya = std::max(0, static_cast<int>(std::floor(cy - reach)));
    const int yb = std::min(p_.size.height - 1, static_cast<int>(std::ceil(cy + reach)));
    for (int y = ya; y <= yb; ++y) {
      float* o = out.ptr<float>(y);
      for (int x = xa; x <= xb; ++x) {
        const double c = coverage_from_distance(signed_distance(i, x, y, t_s));
        if (c > 0) o[x] = static_cast<float>(o[x] * (1 - c) + s.intensity * c);
      }
    }
  }
}

Velocity ShapesScene::flow(int x, int y, double t_s) const {
  for (size_t i = p_.shapes.size(); i-- > 0;)
    if (signed_distance(i, x, y, t_s) < 1.0) return p_.shapes[i].velocity;
  return {};
}

}  // namespace edflow::synth
