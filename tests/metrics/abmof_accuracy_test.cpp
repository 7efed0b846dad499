// What issue 4 asks ABMOF to show on synthetic scenes with exact ground
// truth (small sensors and short scenes, so CI stays quick; the full-size
// figures are in docs/accuracy.md): global flow at 90.5 px/s (Table 3.2),
// slices well under 1 ms above 10,000 px/s (§3.3.2.2), d_avg settling near
// d_targ under feedback while k moves (§6.5.3, Fig. 6.19), SFAST's few
// events and lower AEE on a corner-rich scene (§6.5.1, Table 6.3).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "metrics/flow_run.h"
#include "platforms/davis346zynq/camera_params.h"
#include "synth/dvs_emulator.h"
#include "synth/rotating_scene.h"
#include "synth/shapes_scene.h"
#include "synth/texture_scene.h"

namespace edflow::metrics {
namespace {

struct Outcome {
  AccuracyReport acc;
  std::vector<SliceRecord> slices;
};

Outcome run(const synth::Scene& scene, CornerMode mode, PipelineConfig cfg, const synth::DvsParams& dvs = {},
            int64_t score_from_us = 0) {
  cfg.abmof.sensor_width = cfg.sfast.sensor_width = scene.size().width;
  cfg.abmof.sensor_height = cfg.sfast.sensor_height = scene.size().height;
  FlowRun fr(mode, cfg);
  fr.score_from_us(score_from_us);
  Outcome out;
  fr.on_slice = [&](const SliceRecord& s) { out.slices.push_back(s); };
  synth::emulate(scene, dvs, [&](std::span<const synth::SynthEvent> b) {
    for (const auto& e : b) fr.process(e.ev, synth::Velocity{e.vx_pps, e.vy_pps});
  });
  out.acc = fr.report();
  EXPECT_EQ(fr.interval_mismatches(), 0u);  // edflow_reference and the slice clock agree
  return out;
}

synth::TextureParams texture(cv::Size size, double duration, synth::Velocity v) {
  synth::TextureParams t;
  t.size = size;
  t.duration_s = duration;
  t.velocity = v;
  t.feature_px = 2.0;
  t.intensity_min = 0.2;
  t.seed = 7;
  return t;
}

// Table 3.2: slider_hdr_far, ground truth [90.50, 0] px/s, ABMOF 86.85.
// DAVIS240 size, not smaller: on a 128x96 array half the blocks touch the
// border and the flow comes out 8 % low. Slices last ~130 ms; the first two
// have no vector and the third matches the start-up slice, so scoring
// starts at 0.4 s (3 scored slices).
TEST(AbmofAccuracy, TranslatingTextureAt90_5GivesGlobalFlowWithin5Percent) {
  synth::TextureScene s(texture({240, 180}, 0.8, {90.5, 0}));
  const Outcome o = run(s, CornerMode::Dense, PipelineConfig{}, {}, 400000);
  ASSERT_GT(o.acc.evaluated, 1000u);
  EXPECT_NEAR(o.acc.gt_x.mean, 90.5, 1e-3);
  EXPECT_LT(o.acc.global_flow_error_pct, 5.0)
      << "global flow [" << o.acc.flow_x.mean << ", " << o.acc.flow_y.mean << "] px/s";
}

// §3.3.2.2: pavement_fast at 32k px/s needs slices of 450 us.
TEST(AbmofAccuracy, AboveTenThousandPxPerSecondSlicesAreWellUnderOneMs) {
  synth::TextureScene s(texture({128, 96}, 0.004, {21213.2, 21213.2}));  // 30,000 px/s
  synth::DvsParams dvs;
  dvs.refractory_us = 10;
  const Outcome o = run(s, CornerMode::Dense, PipelineConfig{}, dvs);
  ASSERT_GE(o.slices.size(), 5u);
  double total = 0;
  for (const auto& sl : o.slices) {
    EXPECT_LT(sl.span.duration_us(), 1000) << "slice " << sl.index;
    total += double(sl.span.duration_us());
  }
  EXPECT_LT(total / double(o.slices.size()), 500.0);
  ASSERT_GT(o.acc.evaluated, 1000u);
  EXPECT_LT(o.acc.global_flow_error_pct, 10.0)
      << "global flow [" << o.acc.flow_x.mean << ", " << o.acc.flow_y.mean << "] px/s";
}

// Fig. 6.19: with feedback closed (thesis variant, d_targ 6.3 px), k moves
// as the dot speeds up and d_avg stays near d_targ. The controller steps k
// by the sign of (d_avg - d_targ) each slice, so the median slice sits at
// the target; exposure-limited slices (100 ms at the slow start) cannot
// follow k and are left out.
TEST(AbmofAccuracy, FeedbackHoldsMatchDistanceNearTargetWhileKMoves) {
  synth::RotatingParams p;
  p.size = {200, 200};
  p.center_x = p.center_y = 100;
  p.radius_px = 60;
  p.dot_radius_px = 8;
  p.speed_start_pps = 30;
  p.speed_end_pps = 1500;
  p.duration_s = 4;
  p.background = 0.15;
  synth::RotatingScene s(p);
  // The thesis variant as the commands apply it (scenarios/variants/thesis.toml).
  davis::PlatformConfig camera;
  ParamTree tree;
  davis::configure(camera, tree, {"thesis", "", "", {"feedback.k_init=1000", "rotation.area_threshold=1000"}});
  const PipelineConfig cfg{camera.edflow.abmof, camera.edflow.sfast_ip(), camera.edflow.efast_config()};
  const Outcome o = run(s, CornerMode::Sfast, cfg);
  std::vector<double> d;
  std::vector<int> k;
  for (const auto& sl : o.slices) {
    k.push_back(sl.k);
    if (sl.vectors >= 5 && sl.span.duration_us() < 99000) d.push_back(sl.mean_distance_px);
  }
  ASSERT_GE(d.size(), 20u);
  std::nth_element(d.begin(), d.begin() + long(d.size() / 2), d.end());
  EXPECT_NEAR(d[d.size() / 2], 6.3, 1.5);
  ASSERT_GE(k.size(), 8u);
  const auto [kmin, kmax] = std::minmax_element(k.begin(), k.end());
  EXPECT_GE(double(*kmax) / *kmin, 1.5);
  double first = 0, last = 0;
  const size_t q = k.size() / 4;
  for (size_t i = 0; i < q; ++i) first += k[i], last += k[k.size() - 1 - i];
  EXPECT_GT(first, last) << "k should fall as the dot speeds up";
}

// Table 6.3: corner filtering keeps a few % of the events and, on boxes
// whose long edges suffer the aperture problem, lowers the AEE.
TEST(AbmofAccuracy, SfastProcessesFarFewerEventsAndLowersAeeOnBoxes) {
  synth::ShapesParams sp;
  sp.size = {160, 120};
  sp.duration_s = 0.8;
  sp.background = 0.25;
  const double boxes[][5] = {{20, 30, 60, 40, 0.9}, {90, 60, 50, 70, 0.6}, {40, 90, 70, 30, 0.5},
                             {-40, 50, 50, 50, 0.8}, {130, 20, 40, 40, 0.7}, {-90, 80, 60, 60, 1.0}};
  for (const auto& b : boxes) {
    synth::Shape r;
    r.vertices = {{-b[2] / 2, -b[3] / 2}, {b[2] / 2, -b[3] / 2}, {b[2] / 2, b[3] / 2}, {-b[2] / 2, b[3] / 2}};
    r.x0 = b[0], r.y0 = b[1], r.velocity = {150, 0}, r.intensity = b[4];
    sp.shapes.push_back(r);
  }
  synth::ShapesScene s(sp);
  synth::DvsParams dvs;
  dvs.noise_rate_hz = 0.5;
  const Outcome dense = run(s, CornerMode::Dense, PipelineConfig{}, dvs);
  const Outcome sfast = run(s, CornerMode::Sfast, PipelineConfig{}, dvs);
  ASSERT_GT(sfast.acc.evaluated, 200u);
  EXPECT_LT(sfast.acc.processed_pct, 0.2 * dense.acc.processed_pct);
  EXPECT_LT(sfast.acc.aee_pps.mean, dense.acc.aee_pps.mean);
}

}  // namespace
}  // namespace edflow::metrics
