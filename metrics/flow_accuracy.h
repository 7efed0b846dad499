// Optical-flow accuracy against ground truth, event by event, in the terms
// the thesis reports (Table 3.2: event density, global flow, AEE, AAE;
// Table 6.3: AEE in px, outlier %, event density). Pure arithmetic on
// (estimate, truth) pairs, so each figure is testable with hand-made flows.
#pragma once
#include <cstdint>
#include <string>

#include <boost/accumulators/accumulators.hpp>
#include <boost/accumulators/statistics/mean.hpp>
#include <boost/accumulators/statistics/stats.hpp>
#include <boost/accumulators/statistics/variance.hpp>
#include <nlohmann/json.hpp>

namespace edflow::metrics {

// One valid flow vector and the truth at its event.
struct FlowSample {
  double vx_pps = 0, vy_pps = 0;  // estimate
  double gx_pps = 0, gy_pps = 0;  // ground truth
  double interval_s = 0;          // time between the two matched slices (> 0)
};

struct OutlierRule {
  // KITTI 2015 (cited in §6.5.1): an outlier has an endpoint error above
  // both 3 px and 5 % of the ground-truth magnitude. The error in px is the
  // endpoint error over the matched slices' interval (the displacement error).
  double px = 3.0;
  double fraction_of_gt = 0.05;
};

struct MeanStd {
  double mean = 0, std = 0;
};

struct AccuracyReport {
  uint64_t events = 0;          // every event of the stream
  uint64_t processed = 0;       // events that went through block matching (corners, or all if dense)
  uint64_t valid = 0;           // events with a valid flow vector
  uint64_t evaluated = 0;       // valid vectors with ground truth (the error figures' base)
  double density_pct = 0;       // valid / events (§3.3.2 "ED")
  double processed_pct = 0;     // processed / events (§6.5.1 "event density" of corner methods)
  MeanStd flow_x, flow_y;       // global flow of all valid estimates, px/s (Table 3.2 "GF")
  MeanStd gt_x, gt_y;           // the ground truth at the evaluated events
  // |mean estimate - mean truth| / |mean truth|, both over the evaluated events
  double global_flow_error_pct = 0;
  MeanStd aee_pps;              // endpoint error, px/s
  MeanStd aee_px;               // endpoint error times the slice interval, px
  MeanStd aae_deg;              // angle between estimate and truth, over |truth| > 0
  uint64_t aae_samples = 0;
  double relative_aee_pct = 0;  // mean EE / mean |truth|
  double outlier_pct = 0;       // OutlierRule, KITTI (both limits exceeded)
  double outlier_either_pct = 0;  // either limit exceeded (a stricter reading of §6.5.1)
};

class AccuracyAccumulator {
 public:
  explicit AccuracyAccumulator(OutlierRule rule = {}) : rule_(rule) {}
  void add_event(bool processed) { ++events_, processed_ += processed ? 1 : 0; }
  // A valid vector; with has_truth false only the density and global flow see it.
  void add_vector(const FlowSample& s, bool has_truth = true);
  AccuracyReport report() const;

 private:
  using Acc = boost::accumulators::accumulator_set<
      double, boost::accumulators::stats<boost::accumulators::tag::mean,
                                         boost::accumulators::tag::variance>>;
  OutlierRule rule_;
  uint64_t events_ = 0, processed_ = 0, valid_ = 0, outliers_ = 0, outliers_either_ = 0;
  Acc vx_, vy_, gx_, gy_, ee_pps_, ee_px_, ae_deg_, gt_mag_, evx_, evy_;
};

// The endpoint error (px/s) and the angular error (degrees, in [0, 180];
// negative when the truth is zero and the angle is undefined).
double endpoint_error(const FlowSample& s);
double angular_error_deg(const FlowSample& s);

nlohmann::json to_json(const AccuracyReport& r);
// One CSV header and row with the same fields, for pandas.
std::string csv_header();
std::string csv_row(const std::string& label, const AccuracyReport& r);

}  // namespace edflow::metrics
