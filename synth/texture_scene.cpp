#include "synth/texture_scene.h"

#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace edflow::synth {

cv::Mat periodic_texture(const TextureParams& p) {
  if (p.tile_px < 16) throw std::invalid_argument("texture tile_px must be >= 16");
  cv::RNG rng(p.seed);
  cv::Mat noise(p.tile_px, p.tile_px, CV_32F);
  rng.fill(noise, cv::RNG::UNIFORM, 0.0, 1.0);
  // Blur a wrapped copy and crop it, so the tile is exactly periodic and a
  // long translation never shows a seam (a seam would be a false edge).
  const int pad = static_cast<int>(std::ceil(4 * p.feature_px)) + 1;
  cv::Mat padded, blurred;
  cv::copyMakeBorder(noise, padded, pad, pad, pad, pad, cv::BORDER_WRAP);
  cv::GaussianBlur(padded, blurred, cv::Size(), p.feature_px);
  cv::Mat tile = blurred(cv::Rect(pad, pad, p.tile_px, p.tile_px)).clone();
  cv::normalize(tile, tile, p.intensity_min, p.intensity_max, cv::NORM_MINMAX);
  return tile;
}

TextureScene::TextureScene(const TextureParams& p) : p_(p), tile_(periodic_texture(p)) {}

double TextureScene::max_speed_pps(double) const {
  return std::hypot(p_.velocity.vx, p_.velocity.vy);
}

// I(x, y, t) = T(x - vx t, y - vy t). The sub-pixel part of the shift is the
// same for every pixel, so bilinear interpolation is four integer-shifted
// copies weighted once per frame, in double precision (cv::warpAffine would
// round the shift to 1/32 px and make the intensity move in steps).
void TextureScene::render(double t_s, cv::Mat& out) const {
  const int n = p_.tile_px;
  const double sx = std::fmod(p_.velocity.vx * t_s, n);
  const double sy = std::fmod(p_.velocity.vy * t_s, n);
  const double fx0 = std::floor(-sx), fy0 = std::floor(-sy);
  const double ax = -sx - fx0, ay = -sy - fy0;  // fractional parts in [0, 1)
  const int ix = static_cast<int>(fx0), iy = static_cast<int>(fy0);
  out.create(p_.size, CV_32F);
  auto wrap = [n](int v) { return ((v % n) + n) % n; };
  for (int y = 0; y < p_.size.height; ++y) {
    const float* r0 = tile_.ptr<float>(wrap(y + iy));
    const float* r1 = tile_.ptr<float>(wrap(y + iy + 1));
    float* o = out.ptr<float>(y);
    for (int x = 0; x < p_.size.width; ++x) {
      const int c0 = wrap(x + ix), c1 = wrap(x + ix + 1);
      const double top = (1 - ax) * r0[c0] + ax * r0[c1];
      const double bot = (1 - ax) * r1[c0] + ax * r1[c1];
      o[x] = static_cast<float>((1 - ay) * top + ay * bot);
    }
  }
}

}  // namespace edflow::synth
