// A textured plane translating at constant velocity, like the slider_hdr_far
// poster (90.5 px/s, thesis §3.3.2.1) or the pavement_fast asphalt
// (> 10,000 px/s, §3.3.2.2).
#pragma once
#include <cstdint>

#include "synth/scene.h"

namespace edflow::synth {

struct TextureParams {
  cv::Size size{346, 260};
  double duration_s = 1.0;
  Velocity velocity;            // px/s, constant over the scene
  double feature_px = 2.0;      // Gaussian blur sigma of the random texture (blob size)
  double intensity_min = 0.1;   // darkest texture value (linear intensity)
  double intensity_max = 1.0;   // brightest
  int tile_px = 512;            // the texture repeats every tile_px in x and y
  uint64_t seed = 1;
};

// The random texture tile (CV_32F, exactly periodic in x and y, values in
// [intensity_min, intensity_max]) the texture scenes paint with.
cv::Mat periodic_texture(const TextureParams& p);

class TextureScene : public Scene {
 public:
  explicit TextureScene(const TextureParams& p);
  std::string kind() const override { return "translating_texture"; }
  cv::Size size() const override { return p_.size; }
  double duration_s() const override { return p_.duration_s; }
  void render(double t_s, cv::Mat& out) const override;
  Velocity flow(int, int, double) const override { return p_.velocity; }
  double max_speed_pps(double) const override;

 private:
  TextureParams p_;
  cv::Mat tile_;  // CV_32F, periodic in both axes
};

}  // namespace edflow::synth
