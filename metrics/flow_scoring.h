// Scoring one stream of ABMOF results, wherever they come from: the
// untimed reference (flow_run.h), or what a camera delivered (per-event
// rows of a timed run, or the host's file: delivered_flow.h). Slices are
// timed from the rotation marks alone (slice_clock.h), flow is
// -(ofx, ofy) / (t(slice t-d1) - t(slice t-d2)), and every figure of
// flow_accuracy.h is kept, plus one record per slice.
//
// With IMU ground truth (imu_flow.h) two accumulators run: the main one
// scores each vector against the truth averaged over the interval of the
// two slices it matched (DVSFLOW16's convention: the vector is a
// displacement over that interval), the other against the truth at the
// event's own time ("instantaneous").
#pragma once
#include <cstdint>
#include <functional>
#include <optional>

#include "common/event.h"
#include "metrics/flow_accuracy.h"
#include "metrics/imu_flow.h"
#include "metrics/slice_clock.h"
#include "synth/scene.h"

namespace edflow::metrics {

struct SliceRecord {
  uint64_t index = 0;
  SliceSpan span;
  int k = 0;                  // area threshold the rotator used for this slice (0: not known)
  int feedback_k = 0;         // the feedback controller's k at the slice's end (0: not known)
  uint64_t vectors = 0;       // valid vectors found during the slice
  double mean_distance_px = 0;  // d_avg: mean |(ofx, ofy)| of those vectors
  double gt_speed_pps = 0;    // mean |ground truth| at those vectors' events
  double flow_speed_pps = 0;  // mean |estimate| of those vectors
};

// One evaluated flow event, for per-event CSV output.
struct FlowEvent {
  Event ev;
  bool corner = false;
  FlowSample sample;  // estimate and truth, px/s
};

class FlowScoring {
 public:
  explicit FlowScoring(OutlierRule rule = {}) : acc_(rule), acc_inst_(rule) {}

  // Events before t_us still run (and fill the slices) but are not scored:
  // the first slices of a synthetic scene are a start-up transient (every
  // pixel's reference starts at the first frame, so the first events fire
  // in step), which a long recording dilutes and a short test does not.
  void score_from_us(int64_t t_us) { score_from_us_ = t_us; }
  // IMU ground truth for every vector (the per-event truth passed in is
  // then ignored). The field must outlive this object.
  void use_imu(const ImuFlowField* field) { imu_ = field; }

  AccuracyReport report() const { return acc_.report(); }
  // Against the truth at the event's time (IMU ground truth only).
  std::optional<AccuracyReport> report_instantaneous() const {
    return imu_ ? std::optional(acc_inst_.report()) : std::nullopt;
  }
  uint64_t slices() const { return clock_.slices_closed(); }
  // Vectors the IMU could not score: their interval is outside its samples.
  uint64_t outside_imu() const { return outside_imu_; }

  std::function<void(const SliceRecord&)> on_slice;  // called as each slice closes
  std::function<void(const FlowEvent&)> on_flow;     // called for each valid vector

 protected:
  // Every event that reached ABMOF, in stream order: whether block matching
  // ran on it, whether the slices rotated on it, and (when known) the k
  // used before and the feedback's k after.
  void on_event(const Event& e, bool processed, bool rotation, int k_before = 0, int feedback_k = 0);
  // An event the camera lost before ABMOF: it counts for the density only.
  void on_lost(const Event& e);
  // A valid vector at the event last given to on_event; dt_s the interval
  // of its two slices (> 0); gt the per-event truth, if any.
  void on_vector(const Event& e, bool corner, int ofx, int ofy, double dt_s, std::optional<synth::Velocity> gt);
  const SliceClock& clock() const { return clock_; }

 private:
  AccuracyAccumulator acc_, acc_inst_;
  SliceClock clock_;
  SliceRecord open_;  // statistics of the slice being written
  double dist_sum_ = 0, gt_sum_ = 0, flow_sum_ = 0;
  int64_t score_from_us_ = 0;
  const ImuFlowField* imu_ = nullptr;
  uint64_t outside_imu_ = 0;
};

}  // namespace edflow::metrics
