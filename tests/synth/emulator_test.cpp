// DVS emulator behaviour: counts scale with contrast and distance moved,
// refractory period, time order, determinism, noise and hot pixels.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

#include "synth/dvs_emulator.h"
#include "synth/rotating_scene.h"
#include "synth/shapes_scene.h"
#include "synth/texture_scene.h"

namespace edflow::synth {
namespace {

std::vector<SynthEvent> run(const Scene& s, const DvsParams& p, EmulatorStats* st = nullptr) {
  std::vector<SynthEvent> out;
  EmulatorStats r = emulate(s, p, [&](std::span<const SynthEvent> b) { out.insert(out.end(), b.begin(), b.end()); });
  if (st) *st = r;
  return out;
}

TextureParams small_texture(double vx, double vy, double duration = 0.2) {
  TextureParams t;
  t.size = {64, 48};
  t.duration_s = duration;
  t.velocity = {vx, vy};
  t.feature_px = 2.0;
  t.seed = 3;
  return t;
}

ShapesScene step_edge(double speed_pps, double duration_s = 0.3) {
  ShapesParams sp;
  sp.size = {80, 20};
  sp.duration_s = duration_s;
  sp.background = 0.1;
  Shape edge;
  edge.vertices = {{-200, -50}, {0, -50}, {0, 50}, {-200, 50}};  // right side is the edge
  edge.x0 = 10;
  edge.y0 = 10;
  edge.velocity = {speed_pps, 0};
  edge.intensity = 1.0;
  sp.shapes = {edge};
  return ShapesScene(sp);
}

// A step edge from 0.1 to 1.0 sweeps each pixel once through a log step of
// ln(1.001 / 0.101) = 2.29: floor(2.29 / C) events per pixel, exactly.
TEST(Emulator, EventCountScalesInverselyWithContrastThreshold) {
  ShapesScene s = step_edge(200);
  DvsParams p;
  p.refractory_us = 0;
  std::map<double, size_t> count;
  for (double c : {0.1, 0.2, 0.4}) {
    p.contrast_on = p.contrast_off = c;
    auto ev = run(s, p);
    std::map<int, int> per_pixel;
    for (const auto& e : ev)
      if (e.ev.x >= 11 && e.ev.x <= 69) ++per_pixel[e.ev.y * 80 + e.ev.x];
    const int want = static_cast<int>(std::log(1.001 / 0.101) / c);
    for (auto [px, n] : per_pixel) ASSERT_EQ(n, want) << "C=" << c << " pixel " << px;
    // Pixels the edge swept completely: dark at t = 0 (x >= 11), bright at
    // the end (the edge reaches x = 70 after 0.3 s at 200 px/s).
    EXPECT_EQ(per_pixel.size(), 59u * 20u);
    count[c] = ev.size();
  }
  EXPECT_NEAR(double(count[0.1]) / count[0.2], 22.0 / 11.0, 0.05);
  EXPECT_NEAR(double(count[0.2]) / count[0.4], 11.0 / 5.0, 0.05);
}

TEST(Emulator, EventCountScalesWithSpeed) {
  DvsParams p;
  p.refractory_us = 0;
  const double n1 = static_cast<double>(run(TextureScene(small_texture(100, 0)), p).size());
  const double n3 = static_cast<double>(run(TextureScene(small_texture(300, 0)), p).size());
  // Same duration, three times the distance: about three times the events.
  EXPECT_NEAR(n3 / n1, 3.0, 0.3);
}

TEST(Emulator, RefractoryPeriodIsRespectedPerPixel) {
  TextureScene s(small_texture(2000, 500, 0.05));
  DvsParams p;
  p.contrast_on = p.contrast_off = 0.05;  // many crossings per pixel, fast
  p.refractory_us = 300;
  p.noise_rate_hz = 50;
  EmulatorStats st;
  auto ev = run(s, p, &st);
  std::map<int, int64_t> last;
  for (const auto& e : ev) {
    const int k = e.ev.y * 64 + e.ev.x;
    if (last.contains(k)) {
      ASSERT_GE(e.ev.t_us - last[k], 300) << "pixel " << e.ev.x << "," << e.ev.y;
    }
    last[k] = e.ev.t_us;
  }
  EXPECT_GT(st.refractory_suppressed, 0u);  // the test scene does hit the limit
  p.refractory_us = 0;
  EXPECT_GT(run(s, p).size(), ev.size());
}

TEST(Emulator, TimestampsAreMonotoneAndWithinTheScene) {
  TextureScene s(small_texture(500, -300, 0.1));
  DvsParams p;
  p.noise_rate_hz = 20;
  p.hot_pixels = 3;
  p.hot_pixel_rate_hz = 500;
  auto ev = run(s, p);
  ASSERT_FALSE(ev.empty());
  for (size_t i = 1; i < ev.size(); ++i) ASSERT_LE(ev[i - 1].ev.t_us, ev[i].ev.t_us) << i;
  EXPECT_GE(ev.front().ev.t_us, 0);
  EXPECT_LE(ev.back().ev.t_us, 100000);
}

TEST(Emulator, SameSeedSameStreamOtherSeedOtherStream) {
  TextureScene s(small_texture(300, 100, 0.05));
  DvsParams p;
  p.noise_rate_hz = 100;
  p.threshold_sigma = 0.1;
  p.hot_pixels = 2;
  p.hot_pixel_rate_hz = 200;
  p.seed = 11;
  auto a = run(s, p), b = run(s, p);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i].ev, b[i].ev) << i;
  p.seed = 12;
  auto c = run(s, p);
  bool differ = c.size() != a.size();
  for (size_t i = 0; !differ && i < a.size(); ++i) differ = !(a[i].ev == c[i].ev);
  EXPECT_TRUE(differ);
}

TEST(Emulator, NoiseAndHotPixelRatesMatchTheirParameters) {
  TextureScene s(small_texture(0, 0, 0.5));  // static: every event is noise or hot
  DvsParams p;
  p.noise_rate_hz = 2.0;
  p.hot_pixels = 4;
  p.hot_pixel_rate_hz = 100;
  p.refractory_us = 0;
  EmulatorStats st;
  auto ev = run(s, p, &st);
  EXPECT_EQ(st.signal_events, 0u);
  const double expect = 2.0 * 64 * 48 * 0.5;  // Poisson mean 3072, sigma 55
  EXPECT_NEAR(static_cast<double>(st.noise_events), expect, 5 * std::sqrt(expect));
  std::map<int, int> hot;
  for (const auto& e : ev)
    if (e.kind == EventKind::HotPixel) {
      ++hot[e.ev.y * 64 + e.ev.x];
      EXPECT_EQ(e.ev.p, 1);
    }
  EXPECT_EQ(hot.size(), 4u);
  for (auto [px, n] : hot) EXPECT_NEAR(n, 50, 1) << px;
}

// A vertical step edge at x0 + v t: each ON event marks the moment the edge's
// ramp crosses a threshold at that pixel, so event x against t must follow
// the edge's motion, and every event's ground truth is the edge's velocity.
TEST(Emulator, EventsAndGroundTruthFollowTheSceneMotion) {
  ShapesScene s = step_edge(200);
  DvsParams p;
  p.refractory_us = 0;
  auto ev = run(s, p);
  ASSERT_GT(ev.size(), 500u);
  double st = 0, sx = 0, stt = 0, stx = 0;
  for (const auto& e : ev) {
    ASSERT_EQ(e.ev.p, 1);  // brightening only
    ASSERT_FLOAT_EQ(e.vx_pps, 200.0f);
    ASSERT_FLOAT_EQ(e.vy_pps, 0.0f);
    const double t = e.ev.t_us * 1e-6;
    // The pixel is on the moving ramp when it fires.
    ASSERT_NEAR(e.ev.x, 10 + 200 * t, 1.0) << "t=" << t;
    st += t, sx += e.ev.x, stt += t * t, stx += t * e.ev.x;
  }
  const double n = static_cast<double>(ev.size());
  const double slope = (n * stx - st * sx) / (n * stt - st * st);
  EXPECT_NEAR(slope, 200.0, 2.0);
}

// The rotating dot: every event lies on the dot's outline at its time, and
// its ground truth is the rigid rotation omega x (p - c) there.
TEST(Emulator, RotatingDotEventsLieOnTheDotAndCarryTheRotation) {
  RotatingParams rp;
  rp.size = {120, 120};
  rp.center_x = rp.center_y = 60;
  rp.radius_px = 40;
  rp.dot_radius_px = 6;
  rp.speed_start_pps = 100;
  rp.speed_end_pps = 1000;
  rp.duration_s = 0.5;
  RotatingScene s(rp);
  DvsParams p;
  p.refractory_us = 0;
  auto ev = run(s, p);
  ASSERT_GT(ev.size(), 1000u);
  for (const auto& e : ev) {
    const double t = e.ev.t_us * 1e-6, a = s.angle(t);
    const double d = std::hypot(e.ev.x - (60 + 40 * std::cos(a)), e.ev.y - (60 + 40 * std::sin(a)));
    // On the 1-px antialiasing ramp around radius 6, give or take the
    // motion between two frames (max_px_per_frame) the crossing was
    // interpolated over.
    ASSERT_NEAR(d, 6.0, 0.5 + p.max_px_per_frame + 1e-3) << "t=" << t;
    const double w = s.omega(t);
    ASSERT_NEAR(e.vx_pps, -w * (e.ev.y - 60), 1e-3 * std::abs(w * 60) + 1e-3);
    ASSERT_NEAR(e.vy_pps, w * (e.ev.x - 60), 1e-3 * std::abs(w * 60) + 1e-3);
  }
}

}  // namespace
}  // namespace edflow::synth
