#include "metrics/flow_accuracy.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace edflow::metrics {

namespace ba = boost::accumulators;

double endpoint_error(const FlowSample& s) { return std::hypot(s.vx_pps - s.gx_pps, s.vy_pps - s.gy_pps); }

// 2-D angle between the vectors: the flow is in px/s, where Barron's
// (u, v, 1) convention would mix units; [115] (DVSFLOW16) compares directions.
double angular_error_deg(const FlowSample& s) {
  const double ng = std::hypot(s.gx_pps, s.gy_pps), nv = std::hypot(s.vx_pps, s.vy_pps);
  if (ng <= 0) return -1;
  if (nv <= 0) return 90;  // a zero estimate has no direction: count it as orthogonal
  const double c = std::clamp((s.vx_pps * s.gx_pps + s.vy_pps * s.gy_pps) / (ng * nv), -1.0, 1.0);
  return std::acos(c) * 180 / std::numbers::pi;
}

void AccuracyAccumulator::add_vector(const FlowSample& s, bool has_truth) {
  ++valid_;
  vx_(s.vx_pps), vy_(s.vy_pps);
  if (!has_truth) return;
  evx_(s.vx_pps), evy_(s.vy_pps), gx_(s.gx_pps), gy_(s.gy_pps);
  const double ee = endpoint_error(s), ee_px = ee * s.interval_s;
  const double gmag = std::hypot(s.gx_pps, s.gy_pps);
  ee_pps_(ee), ee_px_(ee_px), gt_mag_(gmag);
  if (const double ae = angular_error_deg(s); ae >= 0) ae_deg_(ae);
  const bool over_px = ee_px > rule_.px, over_rel = ee > rule_.fraction_of_gt * gmag;
  outliers_ += (over_px && over_rel) ? 1 : 0;
  outliers_either_ += (over_px || over_rel) ? 1 : 0;
}

static MeanStd mean_std(const auto& acc) {
  if (ba::count(acc) == 0) return {};
  return {ba::mean(acc), std::sqrt(std::max(0.0, ba::variance(acc)))};
}

AccuracyReport AccuracyAccumulator::report() const {
  AccuracyReport r;
  r.events = events_;
  r.processed = processed_;
  r.valid = valid_;
  r.evaluated = ba::count(ee_pps_);
  auto pct = [](double a, double b) { return b > 0 ? 100.0 * a / b : 0.0; };
  r.density_pct = pct(double(valid_), double(events_));
  r.processed_pct = pct(double(processed_), double(events_));
  r.flow_x = mean_std(vx_), r.flow_y = mean_std(vy_);
  r.gt_x = mean_std(gx_), r.gt_y = mean_std(gy_);
  const double gt_norm = std::hypot(r.gt_x.mean, r.gt_y.mean);
  const MeanStd ex = mean_std(evx_), ey = mean_std(evy_);
  r.global_flow_error_pct = pct(std::hypot(ex.mean - r.gt_x.mean, ey.mean - r.gt_y.mean), gt_norm);
  r.aee_pps = mean_std(ee_pps_), r.aee_px = mean_std(ee_px_), r.aae_deg = mean_std(ae_deg_);
  r.aae_samples = ba::count(ae_deg_);
  r.relative_aee_pct = r.evaluated ? pct(r.aee_pps.mean, ba::mean(gt_mag_)) : 0;
  r.outlier_pct = pct(double(outliers_), double(r.evaluated));
  r.outlier_either_pct = pct(double(outliers_either_), double(r.evaluated));
  return r;
}

static nlohmann::json ms(const MeanStd& m) { return {{"mean", m.mean}, {"std", m.std}}; }

// Without evaluated vectors there is no truth to compare with: the error
// figures are null, not 0 (a perfect score).
nlohmann::json to_json(const AccuracyReport& r) {
  const bool gt = r.evaluated > 0;
  auto or_null = [gt](nlohmann::json v) { return gt ? v : nlohmann::json(nullptr); };
  return {{"events", r.events},
          {"processed", r.processed},
          {"valid", r.valid},
          {"evaluated", r.evaluated},
          {"density_pct", r.density_pct},
          {"processed_pct", r.processed_pct},
          {"global_flow_pps", {{"x", ms(r.flow_x)}, {"y", ms(r.flow_y)}}},
          {"ground_truth_pps", or_null({{"x", ms(r.gt_x)}, {"y", ms(r.gt_y)}})},
          {"global_flow_error_pct", or_null(r.global_flow_error_pct)},
          {"aee_pps", or_null(ms(r.aee_pps))},
          {"aee_px", or_null(ms(r.aee_px))},
          {"aae_deg", or_null(ms(r.aae_deg))},
          {"aae_samples", r.aae_samples},
          {"relative_aee_pct", or_null(r.relative_aee_pct)},
          {"outlier_pct", or_null(r.outlier_pct)},
          {"outlier_either_pct", or_null(r.outlier_either_pct)}};
}

std::string csv_header() {
  return "label,events,processed,valid,evaluated,density_pct,processed_pct,flow_x_mean,flow_x_std,"
         "flow_y_mean,flow_y_std,gt_x_mean,gt_y_mean,global_flow_error_pct,aee_pps,aee_pps_std,"
         "aee_px,aee_px_std,aae_deg,aae_deg_std,relative_aee_pct,outlier_pct,outlier_either_pct";
}

// The truth's figures are empty fields without evaluated vectors (NaN in pandas).
std::string csv_row(const std::string& label, const AccuracyReport& r) {
  const bool gt = r.evaluated > 0;
  auto f = [gt](double v) { return gt ? fmt::format("{:.4f}", v) : std::string(); };
  return fmt::format("{},{},{},{},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{},{},{},{},{},{},{},{},{},{},{},{}",
                     label, r.events, r.processed, r.valid, r.evaluated, r.density_pct, r.processed_pct,
                     r.flow_x.mean, r.flow_x.std, r.flow_y.mean, r.flow_y.std, f(r.gt_x.mean), f(r.gt_y.mean),
                     f(r.global_flow_error_pct), f(r.aee_pps.mean), f(r.aee_pps.std), f(r.aee_px.mean),
                     f(r.aee_px.std), f(r.aae_deg.mean), f(r.aae_deg.std), f(r.relative_aee_pct), f(r.outlier_pct),
                     f(r.outlier_either_pct));
}

}  // namespace edflow::metrics
