// One accuracy run: events (and their ground truth, when there is one)
// through a corner stage (none for dense ABMOF, SFAST, or EFAST) and ABMOF
// from edflow_reference, flow in px/s from the slice times, and the figures
// of flow_accuracy.h plus one record per slice (k, exposure, d_avg: the
// quantities of Fig. 6.19).
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "metrics/flow_accuracy.h"
#include "metrics/efast.h"
#include "reference/abmof_as_built.h"
#include "reference/sfast_as_built.h"
#include "metrics/slice_clock.h"
#include "synth/scene.h"

namespace edflow::metrics {

// The blocks an accuracy run builds, filled from the camera's parameter
// tree (`edflow-vp accuracy` binds it like every command): SFAST with the
// shared rotation (ref::with_shared_rotation), ABMOF, EFAST's streaks.
struct PipelineConfig {
  ref::AbmofConfig abmof;
  ref::SfastConfig sfast;
  EfastConfig efast;
};

enum class CornerMode { Dense, Sfast, Efast };
CornerMode parse_corner_mode(const std::string& name);  // dense | sfast | efast
std::string to_string(CornerMode m);

struct SliceRecord {
  uint64_t index = 0;
  SliceSpan span;
  int k = 0;                  // area threshold the rotator used for this slice
  int feedback_k = 0;         // the feedback controller's k at the slice's end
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

class FlowRun {
 public:
  FlowRun(CornerMode mode, const PipelineConfig& cfg, OutlierRule rule = {});
  ~FlowRun();

  // One event, in stream order; gt is the true velocity there (nullopt:
  // no ground truth, the event still runs and counts for density).
  void process(const Event& e, std::optional<synth::Velocity> gt);
  // Events before t_us still run (and fill the slices) but are not scored:
  // the first slices of a synthetic scene are a start-up transient (every
  // pixel's reference starts at the first frame, so the first events fire
  // in step), which a long recording dilutes and a short test does not.
  void score_from_us(int64_t t_us) { score_from_us_ = t_us; }
  AccuracyReport report() const { return acc_.report(); }
  uint64_t corners() const { return corners_; }
  uint64_t slices() const { return clock_.slices_closed(); }
  // Vectors whose slice interval from edflow_reference differs from the one
  // metrics/slice_clock.h derives from the rotation events (should be 0).
  uint64_t interval_mismatches() const { return interval_mismatches_; }

  std::function<void(const SliceRecord&)> on_slice;  // called as each slice closes
  std::function<void(const FlowEvent&)> on_flow;     // called for each valid vector

 private:
  struct Pipeline;
  CornerMode mode_;
  std::unique_ptr<Pipeline> p_;
  AccuracyAccumulator acc_;
  SliceClock clock_;
  SliceRecord open_;  // statistics of the slice being written
  double dist_sum_ = 0, gt_sum_ = 0, flow_sum_ = 0;
  uint64_t corners_ = 0;
  int64_t score_from_us_ = 0;
  uint64_t interval_mismatches_ = 0;
};

}  // namespace edflow::metrics
