// The IMU ground truth end to end (issue 24): a camera panning and tilting
// in front of a textured wall, rendered through the DVS emulator, its ideal
// gyro trace (deg/s, camera-view axes) turned into flow by ImuFlowField,
// and ABMOF's measured flow scored against it. The truth from the gyro must
// equal the scene's exact per-event flow, and the measurement must agree
// with it in direction and speed: a wrong sign, axis or unit (deg for rad,
// mm for px) would put the global flow error at 100 % or more.
#include <gtest/gtest.h>

#include <cmath>

#include "metrics/flow_run.h"
#include "synth/camera_rotation_scene.h"
#include "synth/dvs_emulator.h"

namespace edflow::metrics {
namespace {

TEST(ImuScene, GyroTruthMatchesTheSceneAndTheMeasuredFlow) {
  synth::CameraRotationParams p;
  p.duration_s = 0.3;
  p.rate_dps = {4, 20, 0};        // tilting up a little while panning right
  p.amplitude_dps = {0, 5, 0};
  p.period_s = 0.3;
  const synth::CameraRotationScene scene(p);
  const std::vector<ImuSample> gyro = scene.gyro_trace(1000);
  const ImuFlowField field(gyro, ImuCameraConfig::for_format("aedat4"), 346, 260);
  EXPECT_NEAR(field.intrinsics().f_px, 243.243, 1e-3);  // 4.5 mm / 18.5 um

  FlowRun run(CornerMode::Dense, pipeline_config("as-built"));
  run.use_imu(&field);
  run.score_from_us(60000);  // past the start-up transient of a synthetic scene
  synth::DvsParams dvs;
  double worst = 0;
  uint64_t events = 0;
  synth::emulate(scene, dvs, [&](std::span<const synth::SynthEvent> batch) {
    for (const auto& e : batch) {
      ++events;
      // The truth from the gyro trace is the scene's own motion field.
      if (const auto v = field.flow_at(e.ev.x, e.ev.y, double(e.ev.t_us)))
        worst = std::max(worst, std::hypot(v->vx - e.vx_pps, v->vy - e.vy_pps));
      run.process(e.ev, std::nullopt);
    }
  });
  ASSERT_GT(events, 10000u);
  EXPECT_LT(worst, 0.5);  // px/s, of ~90 px/s: the 1 kHz trace's linear interpolation of the sine
  const AccuracyReport a = run.report();
  ASSERT_GT(a.evaluated, 1000u);
  // Panning right moves the image left (-x), tilting up moves it down (+y).
  EXPECT_LT(a.gt_x.mean, -70);
  EXPECT_GT(a.gt_y.mean, 10);
  EXPECT_LT(a.global_flow_error_pct, 15) << "flow [" << a.flow_x.mean << ", " << a.flow_y.mean << "] vs GT ["
                                          << a.gt_x.mean << ", " << a.gt_y.mean << "]";
  EXPECT_LT(a.aae_deg.mean, 20);
  EXPECT_LT(a.aee_px.mean, 1.5);
  // The instantaneous variant is scored too, against the same vectors.
  ASSERT_TRUE(run.report_instantaneous());
  EXPECT_EQ(run.report_instantaneous()->evaluated, a.evaluated);
  EXPECT_EQ(run.outside_imu(), 0u);
}

}  // namespace
}  // namespace edflow::metrics
