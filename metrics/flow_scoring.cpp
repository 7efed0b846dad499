#include "metrics/flow_scoring.h"

#include <cmath>

namespace edflow::metrics {

void FlowScoring::on_event(const Event& e, bool processed, bool rotation, int k_before, int feedback_k) {
  if (auto closed = clock_.on_event(e.t_us, rotation)) {
    open_.span = *closed;
    open_.k = k_before;  // the k that ended it, before this rotation's step
    open_.feedback_k = feedback_k;
    if (open_.vectors) {
      open_.mean_distance_px = dist_sum_ / double(open_.vectors);
      open_.gt_speed_pps = gt_sum_ / double(open_.vectors);
      open_.flow_speed_pps = flow_sum_ / double(open_.vectors);
    }
    if (on_slice) on_slice(open_);
    open_ = SliceRecord{};
    open_.index = clock_.slices_closed();
    dist_sum_ = gt_sum_ = flow_sum_ = 0;
  }
  if (e.t_us >= score_from_us_) {
    acc_.add_event(processed);
    if (imu_) acc_inst_.add_event(processed);
  }
}

void FlowScoring::on_lost(const Event& e) {
  if (e.t_us < score_from_us_) return;
  acc_.add_event(false);
  if (imu_) acc_inst_.add_event(false);
}

void FlowScoring::on_vector(const Event& e, bool corner, int ofx, int ofy, double dt_s,
                            std::optional<synth::Velocity> gt) {
  // The vector points from the current slice back to the older one
  // (DESIGN.md, golden README), so the motion is its negative.
  FlowSample s;
  s.vx_pps = -ofx / dt_s;
  s.vy_pps = -ofy / dt_s;
  s.interval_s = dt_s;
  ++open_.vectors;
  dist_sum_ += std::hypot(ofx, ofy);
  flow_sum_ += std::hypot(s.vx_pps, s.vy_pps);
  if (e.t_us < score_from_us_) return;
  std::optional<synth::Velocity> inst;
  if (imu_) {
    gt.reset();
    if (auto span = clock_.match_span_us()) gt = imu_->flow_over(e.x, e.y, span->first, span->second);
    inst = imu_->flow_at(e.x, e.y, double(e.t_us));
    if (!gt) ++outside_imu_;
    FlowSample si = s;
    if (inst) si.gx_pps = inst->vx, si.gy_pps = inst->vy;
    acc_inst_.add_vector(si, inst.has_value());
  }
  if (gt) {
    s.gx_pps = gt->vx;
    s.gy_pps = gt->vy;
    gt_sum_ += std::hypot(s.gx_pps, s.gy_pps);
  }
  acc_.add_vector(s, gt.has_value());
  if (on_flow) on_flow({e, corner, s});
}

}  // namespace edflow::metrics
