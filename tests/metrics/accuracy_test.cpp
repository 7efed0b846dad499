// Accuracy maths on hand-made flows whose AEE, AAE, outliers, density and
// global flow are known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "metrics/flow_accuracy.h"

namespace edflow::metrics {
namespace {

FlowSample sample(double vx, double vy, double gx, double gy, double dt = 0.05) {
  return {vx, vy, gx, gy, dt};
}

TEST(Accuracy, PerfectFlowHasNoError) {
  AccuracyAccumulator acc;
  for (int i = 0; i < 10; ++i) {
    acc.add_event(true);
    acc.add_vector(sample(90.5, 0, 90.5, 0));
  }
  const AccuracyReport r = acc.report();
  EXPECT_EQ(r.valid, 10u);
  EXPECT_DOUBLE_EQ(r.aee_pps.mean, 0);
  EXPECT_DOUBLE_EQ(r.aae_deg.mean, 0);
  EXPECT_DOUBLE_EQ(r.outlier_pct, 0);
  EXPECT_DOUBLE_EQ(r.global_flow_error_pct, 0);
  EXPECT_DOUBLE_EQ(r.flow_x.mean, 90.5);
  EXPECT_DOUBLE_EQ(r.density_pct, 100);
}

TEST(Accuracy, EndpointAndAngularErrorsOfKnownVectors) {
  EXPECT_DOUBLE_EQ(endpoint_error(sample(100, 10, 100, 0)), 10);
  EXPECT_NEAR(angular_error_deg(sample(100, 10, 100, 0)), std::atan(0.1) * 180 / std::numbers::pi, 1e-12);
  EXPECT_DOUBLE_EQ(endpoint_error(sample(-100, 0, 100, 0)), 200);
  EXPECT_NEAR(angular_error_deg(sample(-100, 0, 100, 0)), 180, 1e-9);
  EXPECT_NEAR(angular_error_deg(sample(0, 50, 100, 0)), 90, 1e-9);
  EXPECT_DOUBLE_EQ(angular_error_deg(sample(0, 0, 100, 0)), 90);  // zero estimate
  EXPECT_LT(angular_error_deg(sample(5, 0, 0, 0)), 0);            // undefined: no truth motion
}

TEST(Accuracy, MeansStdsAndPixelErrorsOverASet) {
  AccuracyAccumulator acc;
  // Estimates 80, 100, 120 px/s against a truth of 100: EE 20, 0, 20.
  for (double vx : {80.0, 100.0, 120.0}) {
    acc.add_event(true);
    acc.add_vector(sample(vx, 0, 100, 0, 0.1));
  }
  for (int i = 0; i < 7; ++i) acc.add_event(i < 2);  // 7 events without a vector
  const AccuracyReport r = acc.report();
  EXPECT_EQ(r.events, 10u);
  EXPECT_EQ(r.processed, 5u);
  EXPECT_DOUBLE_EQ(r.density_pct, 30);
  EXPECT_DOUBLE_EQ(r.processed_pct, 50);
  EXPECT_DOUBLE_EQ(r.flow_x.mean, 100);
  EXPECT_NEAR(r.flow_x.std, std::sqrt(800.0 / 3), 1e-9);  // population std
  EXPECT_NEAR(r.aee_pps.mean, 40.0 / 3, 1e-9);
  EXPECT_NEAR(r.aee_px.mean, 4.0 / 3, 1e-9);  // x 0.1 s
  EXPECT_NEAR(r.relative_aee_pct, 100 * (40.0 / 3) / 100, 1e-9);
  EXPECT_NEAR(r.aae_deg.mean, 0, 1e-9);  // all along the truth
  EXPECT_DOUBLE_EQ(r.global_flow_error_pct, 0);
}

TEST(Accuracy, OutliersNeedBothLimitsAsInKitti) {
  AccuracyAccumulator acc;
  acc.add_vector(sample(140, 0, 100, 0, 0.1));   // 4 px and 40 %: outlier
  acc.add_vector(sample(110, 0, 100, 0, 0.1));   // 1 px, 10 %: only the relative limit
  acc.add_vector(sample(1040, 0, 1000, 0, 0.1)); // 4 px, 4 %: only the pixel limit
  acc.add_vector(sample(101, 0, 100, 0, 0.1));   // neither
  const AccuracyReport r = acc.report();
  EXPECT_DOUBLE_EQ(r.outlier_pct, 25);
  EXPECT_DOUBLE_EQ(r.outlier_either_pct, 75);
}

TEST(Accuracy, GlobalFlowErrorAndAngularErrorSkipUndefinedAngles) {
  AccuracyAccumulator acc;
  acc.add_vector(sample(86.85, 0.17, 90.5, 0));
  acc.add_vector(sample(3, 4, 0, 0));  // truth zero: in AEE, not in AAE
  const AccuracyReport r = acc.report();
  EXPECT_EQ(r.aae_samples, 1u);
  EXPECT_NEAR(r.aee_pps.mean, (std::hypot(3.65, 0.17) + 5) / 2, 1e-9);
  const double mx = (86.85 + 3) / 2, my = (0.17 + 4) / 2;
  EXPECT_NEAR(r.global_flow_error_pct, 100 * std::hypot(mx - 45.25, my) / 45.25, 1e-9);
}

TEST(Accuracy, VectorsWithoutTruthCountForDensityAndGlobalFlowOnly) {
  AccuracyAccumulator acc;
  for (int i = 0; i < 4; ++i) acc.add_event(true);
  acc.add_vector(sample(100, 0, 100, 0), true);
  acc.add_vector(sample(300, 0, 0, 0), false);
  const AccuracyReport r = acc.report();
  EXPECT_EQ(r.valid, 2u);
  EXPECT_EQ(r.evaluated, 1u);
  EXPECT_DOUBLE_EQ(r.density_pct, 50);
  EXPECT_DOUBLE_EQ(r.flow_x.mean, 200);
  EXPECT_DOUBLE_EQ(r.aee_pps.mean, 0);
  EXPECT_DOUBLE_EQ(r.global_flow_error_pct, 0);  // over the evaluated vector only
}

TEST(Accuracy, JsonAndCsvCarryTheSameFigures) {
  AccuracyAccumulator acc;
  acc.add_event(true);
  acc.add_vector(sample(100, 10, 100, 0));
  const AccuracyReport r = acc.report();
  const auto j = to_json(r);
  EXPECT_DOUBLE_EQ(j["aee_pps"]["mean"].get<double>(), 10);
  EXPECT_EQ(j["valid"].get<uint64_t>(), 1u);
  const std::string row = csv_row("x", r);
  const std::string header = csv_header();
  EXPECT_EQ(std::count(row.begin(), row.end(), ','), std::count(header.begin(), header.end(), ','));
  EXPECT_NE(row.find(",10.0000,"), std::string::npos) << row;
}

// Issue 24: without ground truth the error figures are unknown, not 0.
TEST(Accuracy, WithoutGroundTruthTheErrorFiguresAreNullNotZero) {
  AccuracyAccumulator acc;
  acc.add_event(true);
  acc.add_vector(sample(100, 10, 0, 0), /*has_truth=*/false);
  const AccuracyReport r = acc.report();
  const auto j = to_json(r);
  EXPECT_DOUBLE_EQ(j["density_pct"].get<double>(), 100);
  for (const char* k : {"aee_pps", "aee_px", "aae_deg", "ground_truth_pps", "global_flow_error_pct",
                        "outlier_pct", "relative_aee_pct"})
    EXPECT_TRUE(j[k].is_null()) << k << " = " << j[k];
  const std::string row = csv_row("x", r);
  EXPECT_NE(row.find(",,,"), std::string::npos) << row;  // empty fields, not 0.0000
}

}  // namespace
}  // namespace edflow::metrics
