#include "synth/scene_spec.h"

#include <cmath>
#include <numbers>

#include "synth/camera_rotation_scene.h"
#include "synth/rotating_scene.h"
#include "synth/shapes_scene.h"
#include "synth/texture_scene.h"

namespace edflow::synth {
namespace {

double positive(TomlSection& t, const std::string& key, std::optional<double> fallback = {}) {
  const double v = t.number(key, fallback);
  if (!(v > 0)) t.fail(key, "must be > 0");
  return v;
}

Velocity velocity(TomlSection& t, const std::string& key) {
  const auto v = t.pair(key);
  return {v[0], v[1]};
}

std::unique_ptr<Scene> texture(TomlSection& s, cv::Size size, double duration) {
  TextureParams p;
  p.size = size;
  p.duration_s = duration;
  p.velocity = velocity(s, "velocity_pps");
  p.feature_px = positive(s, "feature_px", p.feature_px);
  p.intensity_min = positive(s, "intensity_min", p.intensity_min);
  p.intensity_max = positive(s, "intensity_max", p.intensity_max);
  if (p.intensity_max <= p.intensity_min) s.fail("intensity_max", "must exceed intensity_min");
  p.tile_px = static_cast<int>(s.integer("tile_px", p.tile_px));
  if (p.tile_px < 16) s.fail("tile_px", "must be >= 16");
  p.seed = static_cast<uint64_t>(s.integer("seed", 1));
  return std::make_unique<TextureScene>(p);
}

std::unique_ptr<Scene> rotating(TomlSection& s, cv::Size size, double duration) {
  RotatingParams p;
  p.size = size;
  p.duration_s = duration;
  const std::string shape = s.string("shape", "dot");
  if (shape == "dot") p.shape = RotatingShape::Dot;
  else if (shape == "bar") p.shape = RotatingShape::Bar;
  else s.fail("shape", "expected \"dot\" or \"bar\"");
  const auto c = s.pair("center", std::array<double, 2>{size.width / 2.0, size.height / 2.0});
  p.center_x = c[0];
  p.center_y = c[1];
  p.radius_px = positive(s, "radius_px", p.radius_px);
  p.dot_radius_px = positive(s, "dot_radius_px", p.dot_radius_px);
  p.bar_width_px = positive(s, "bar_width_px", p.bar_width_px);
  p.speed_start_pps = positive(s, "speed_start_pps");
  p.speed_end_pps = positive(s, "speed_end_pps");
  p.foreground = positive(s, "foreground", p.foreground);
  p.background = positive(s, "background", p.background);
  return std::make_unique<RotatingScene>(p);
}

// Rates about the camera's axes, deg/s: KEY_tilt_dps, KEY_pan_dps, KEY_roll_dps.
std::array<double, 3> axes(TomlSection& t, const std::string& key, std::array<double, 3> fallback) {
  return {t.number(key + "_tilt_dps", fallback[0]), t.number(key + "_pan_dps", fallback[1]),
          t.number(key + "_roll_dps", fallback[2])};
}

std::unique_ptr<Scene> camera_rotation(TomlSection& s, cv::Size size, double duration) {
  CameraRotationParams p;
  p.size = size;
  p.duration_s = duration;
  const double lens_mm = positive(s, "lens_mm", 4.5), pixel_um = positive(s, "pixel_um", 18.5);
  p.focal_px = lens_mm * 1000 / pixel_um;
  p.rate_dps = axes(s, "rate", p.rate_dps);
  p.amplitude_dps = axes(s, "amplitude", p.amplitude_dps);
  p.period_s = positive(s, "period_s", p.period_s);
  p.texture.feature_px = positive(s, "feature_px", p.texture.feature_px);
  p.texture.seed = static_cast<uint64_t>(s.integer("seed", 1));
  return std::make_unique<CameraRotationScene>(p);
}

Shape shape(TomlSection& t) {
  Shape sh;
  const std::string type = t.string("type");
  const auto pos = t.pair("position");
  sh.x0 = pos[0];
  sh.y0 = pos[1];
  sh.velocity = velocity(t, "velocity_pps");
  sh.intensity = positive(t, "intensity");
  if (type == "rect") {
    const auto wh = t.pair("size");
    const double a = t.number("angle_deg", 0.0) * std::numbers::pi / 180;
    const double hw = wh[0] / 2, hh = wh[1] / 2;
    for (auto [x, y] : {std::array{-hw, -hh}, {hw, -hh}, {hw, hh}, {-hw, hh}})
      sh.vertices.push_back({x * std::cos(a) - y * std::sin(a), x * std::sin(a) + y * std::cos(a)});
  } else if (type == "polygon") {
    sh.vertices = t.pairs("vertices");
    if (sh.vertices.size() < 3) t.fail("vertices", "a polygon needs at least 3 vertices");
  } else if (type == "disc") {
    sh.disc_radius_px = positive(t, "radius_px");
  } else {
    t.fail("type", "expected \"rect\", \"polygon\" or \"disc\"");
  }
  return sh;
}

std::unique_ptr<Scene> shapes(TomlSection& s, cv::Size size, double duration) {
  ShapesParams p;
  p.size = size;
  p.duration_s = duration;
  p.background = positive(s, "background", p.background);
  for (TomlSection* t : s.tables("shape")) p.shapes.push_back(shape(*t));
  if (p.shapes.empty()) s.fail("shape", "at least one [[scene.shape]] is needed");
  try {
    return std::make_unique<ShapesScene>(std::move(p));
  } catch (const std::invalid_argument& e) {
    s.fail("shape", e.what());
  }
}

DvsParams dvs(TomlSection* t) {
  DvsParams p;
  if (!t) return p;
  p.contrast_on = positive(*t, "contrast_on", p.contrast_on);
  p.contrast_off = positive(*t, "contrast_off", p.contrast_off);
  p.threshold_sigma = t->number("threshold_sigma", p.threshold_sigma);
  if (p.threshold_sigma < 0 || p.threshold_sigma > 1) t->fail("threshold_sigma", "must be in [0, 1]");
  p.refractory_us = t->integer("refractory_us", p.refractory_us);
  if (p.refractory_us < 0) t->fail("refractory_us", "must be >= 0");
  p.noise_rate_hz = t->number("noise_rate_hz", p.noise_rate_hz);
  if (p.noise_rate_hz < 0) t->fail("noise_rate_hz", "must be >= 0");
  p.hot_pixels = static_cast<int>(t->integer("hot_pixels", p.hot_pixels));
  if (p.hot_pixels < 0) t->fail("hot_pixels", "must be >= 0");
  p.hot_pixel_rate_hz = t->number("hot_pixel_rate_hz", p.hot_pixel_rate_hz);
  if (p.hot_pixel_rate_hz < 0) t->fail("hot_pixel_rate_hz", "must be >= 0");
  p.seed = static_cast<uint64_t>(t->integer("seed", static_cast<int64_t>(p.seed)));
  p.max_px_per_frame = positive(*t, "max_px_per_frame", p.max_px_per_frame);
  p.min_frame_dt_us = t->integer("min_frame_dt_us", p.min_frame_dt_us);
  p.max_frame_dt_us = t->integer("max_frame_dt_us", p.max_frame_dt_us);
  if (p.min_frame_dt_us < 1) t->fail("min_frame_dt_us", "must be >= 1");
  if (p.max_frame_dt_us < p.min_frame_dt_us) t->fail("max_frame_dt_us", "must be >= min_frame_dt_us");
  p.log_eps = positive(*t, "log_eps", p.log_eps);
  return p;
}

}  // namespace

SceneSpec parse_scene_spec(const TomlFile& file) {
  TomlSection top(file, file.root, "");
  SceneSpec spec;
  spec.name = top.string("name");
  spec.description = top.string("description", "");
  cv::Size size{346, 260};  // the DAVIS346
  if (TomlSection* sensor = top.table("sensor", true)) {
    size.width = static_cast<int>(sensor->integer("width", size.width));
    size.height = static_cast<int>(sensor->integer("height", size.height));
    if (size.width < 1 || size.width > 4096) sensor->fail("width", "must be in [1, 4096]");
    if (size.height < 1 || size.height > 4096) sensor->fail("height", "must be in [1, 4096]");
  }
  TomlSection& s = *top.table("scene");
  const std::string kind = s.string("kind");
  const double duration = positive(s, "duration_s");
  if (kind == "translating_texture") spec.scene = texture(s, size, duration);
  else if (kind == "rotating") spec.scene = rotating(s, size, duration);
  else if (kind == "shapes") spec.scene = shapes(s, size, duration);
  else if (kind == "camera_rotation") spec.scene = camera_rotation(s, size, duration);
  else s.fail("kind", "expected \"translating_texture\", \"rotating\", \"shapes\" or \"camera_rotation\"");
  spec.dvs = dvs(top.table("dvs", true));
  top.finish();
  return spec;
}

SceneSpec load_scene_spec(const std::string& path) {
  return parse_scene_spec(TomlFile::parse(path));
}

}  // namespace edflow::synth
