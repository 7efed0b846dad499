#include "apps/flow_render.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

namespace edflow::app {

namespace {

constexpr int kLegend = 44;  // colour wheel radius, pixels

double angle_of(double dx, double dy) {
  double a = std::atan2(dy, dx);
  return a < 0 ? a + 2 * std::numbers::pi : a;
}

}  // namespace

cv::Scalar direction_colour(double dx, double dy) {
  const double hue = angle_of(dx, dy) / (2 * std::numbers::pi) * 180.0;  // OpenCV's 8-bit hue: 0..180
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(std::min(hue, 179.0), 255, 255)), bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const auto c = bgr.at<cv::Vec3b>(0, 0);
  return {static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])};
}

FlowFrame::FlowFrame(int width, int height, int scale)
    : width_(width), height_(height), scale_(scale), counts_(static_cast<size_t>(width) * height, 0) {}

void FlowFrame::add(const RenderedEvent& r) {
  if (r.e.x >= width_ || r.e.y >= height_) return;
  ++events_;
  auto& c = counts_[static_cast<size_t>(r.e.y) * width_ + r.e.x];
  if (c < 0xFFFF) ++c;
  if (r.valid && (r.ofx || r.ofy)) {
    vectors_.push_back(r);
    const double a = angle_of(-r.ofx, -r.ofy);
    ++directions_[static_cast<size_t>(a / (2 * std::numbers::pi) * 16) % 16];
  } else if (r.corner) {
    corners_.push_back(r);
  }
}

cv::Mat FlowFrame::draw(const std::string& caption) const {
  const int s = scale_, legend_w = 2 * kLegend + 40;
  cv::Mat img(height_ * s + 24, width_ * s + legend_w, CV_8UC3, cv::Scalar(0, 0, 0));
  // Events: grey by count (4 events and more: white).
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x)
      if (const int c = counts_[static_cast<size_t>(y) * width_ + x])
        cv::rectangle(img, {x * s, y * s}, {x * s + s - 1, y * s + s - 1},
                      cv::Scalar::all(std::min(255, 60 + 50 * c)), cv::FILLED);
  for (const auto& r : corners_) cv::circle(img, {r.e.x * s + s / 2, r.e.y * s + s / 2}, s, {200, 120, 0}, 1);
  // Vectors: the motion is minus the output vector (it points back to the older slice).
  for (const auto& r : vectors_) {
    const cv::Point from(r.e.x * s + s / 2, r.e.y * s + s / 2), to(from.x - r.ofx * s, from.y - r.ofy * s);
    cv::arrowedLine(img, from, to, direction_colour(-r.ofx, -r.ofy), 1, cv::LINE_AA, 0, 0.3);
  }
  // Legend: the colour wheel, and the share of vectors per direction as bars around it.
  const cv::Point c(width_ * s + legend_w / 2, kLegend + 30);
  for (int dy = -kLegend; dy <= kLegend; ++dy)
    for (int dx = -kLegend; dx <= kLegend; ++dx)
      if (dx * dx + dy * dy <= kLegend * kLegend / 4 * 4 && dx * dx + dy * dy >= kLegend * kLegend / 4) {
        const auto col = direction_colour(dx, dy);
        img.at<cv::Vec3b>(c.y + dy, c.x + dx) = cv::Vec3b(static_cast<uint8_t>(col[0]), static_cast<uint8_t>(col[1]),
                                                            static_cast<uint8_t>(col[2]));
      }
  const uint64_t most = std::max<uint64_t>(1, *std::max_element(directions_.begin(), directions_.end()));
  for (size_t b = 0; b < directions_.size(); ++b) {
    const double a = (b + 0.5) * 2 * std::numbers::pi / 16;
    const double len = 1.0 * kLegend * directions_[b] / most;
    const cv::Point p0(c.x + static_cast<int>(std::cos(a) * (kLegend / 2 - 2)),
                       c.y + static_cast<int>(std::sin(a) * (kLegend / 2 - 2)));
    const cv::Point p1(p0.x - static_cast<int>(std::cos(a) * len * 0.45), p0.y - static_cast<int>(std::sin(a) * len * 0.45));
    if (directions_[b]) cv::line(img, p0, p1, {255, 255, 255}, 2, cv::LINE_AA);
  }
  cv::putText(img, "motion", {c.x - 24, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {255, 255, 255}, 1, cv::LINE_AA);
  const int ty = c.y + kLegend + 24;
  cv::putText(img, fmt::format("{} events", events_), {width_ * s + 6, ty}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
              {255, 255, 255}, 1, cv::LINE_AA);
  cv::putText(img, fmt::format("{} vectors", vectors_.size()), {width_ * s + 6, ty + 16}, cv::FONT_HERSHEY_SIMPLEX,
              0.4, {255, 255, 255}, 1, cv::LINE_AA);
  cv::putText(img, fmt::format("{} corners", corners_.size() + vectors_.size()), {width_ * s + 6, ty + 32},
              cv::FONT_HERSHEY_SIMPLEX, 0.4, {200, 120, 0}, 1, cv::LINE_AA);
  cv::putText(img, caption, {4, height_ * s + 17}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {255, 255, 255}, 1, cv::LINE_AA);
  return img;
}

}  // namespace edflow::app
