#include "metrics/flow_run.h"

#include <cmath>
#include <stdexcept>

#include "metrics/efast.h"
#include "reference/abmof_as_built.h"
#include "reference/edflow_reference.h"

namespace edflow::metrics {

CornerMode parse_corner_mode(const std::string& name) {
  if (name == "dense") return CornerMode::Dense;
  if (name == "sfast") return CornerMode::Sfast;
  if (name == "efast") return CornerMode::Efast;
  throw std::invalid_argument("mode '" + name + "': expected dense, sfast or efast");
}

std::string to_string(CornerMode m) {
  switch (m) {
    case CornerMode::Dense: return "dense";
    case CornerMode::Sfast: return "sfast";
    case CornerMode::Efast: return "efast";
  }
  return "?";
}

// SFAST mode runs edflow_reference's own EDFLOW pipeline (SFAST -> ABMOF,
// with both rotators following the feedback k when the loop is closed), so
// the flow scored here is exactly the reference run; the other modes drive
// ABMOF alone, with every event (dense) or at EFAST's corners.
struct FlowRun::Pipeline {
  explicit Pipeline(const PipelineConfig& c, CornerMode mode) : abmof(c.abmof), efast(c.efast) {
    if (mode == CornerMode::Sfast) {
      ref::EdflowConfig e;
      e.sfast = c.sfast;
      e.abmof = c.abmof;
      edflow = std::make_unique<ref::EdflowReference>(e);
    }
  }
  const ref::AbmofAsBuilt& abmof_now() const { return edflow ? edflow->abmof() : abmof; }
  ref::AbmofAsBuilt abmof;
  Efast efast;
  std::unique_ptr<ref::EdflowReference> edflow;
};

FlowRun::FlowRun(CornerMode mode, const PipelineConfig& cfg, OutlierRule rule)
    : mode_(mode), acc_(rule) {
  PipelineConfig c = cfg;
  c.abmof.match.dense = mode == CornerMode::Dense;
  p_ = std::make_unique<Pipeline>(c, mode);
}

FlowRun::~FlowRun() = default;

void FlowRun::process(const Event& e, std::optional<synth::Velocity> gt) {
  const int k_before = p_->abmof_now().rotator().area_threshold();
  bool corner = true;
  ref::AbmofResult r;
  if (mode_ == CornerMode::Sfast) {
    const ref::EdflowRow row = p_->edflow->process(e);
    corner = row.sfast.corner;
    r = row.abmof;
  } else {
    if (mode_ == CornerMode::Efast) corner = p_->efast.process(e);
    r = p_->abmof.process(e, corner);
  }
  corners_ += (mode_ != CornerMode::Dense && corner) ? 1 : 0;
  if (auto closed = clock_.on_event(e.t_us, r.rotation)) {
    open_.span = *closed;
    open_.k = k_before;  // the k that ended it, before this rotation's step
    open_.feedback_k = p_->abmof_now().feedback().threshold();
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
  const bool scored = e.t_us >= score_from_us_;
  if (scored) acc_.add_event(mode_ == CornerMode::Dense || corner);
  if (!r.valid) return;
  // The vector points from the current slice back to the older one
  // (DESIGN.md, golden README), so the motion is its negative.
  // The reference's interval (AbmofResult::slice_interval_us) is the one
  // used; the slice clock, computed from the rotation flags alone, must agree.
  const auto mine = clock_.match_interval_s();
  const std::optional<double> dt =
      r.slice_interval_us > 0 ? std::optional<double>(r.slice_interval_us * 1e-6) : std::nullopt;
  if (!mine || !dt || std::abs(*mine - *dt) > 1e-9) ++interval_mismatches_;
  if (!dt) return;  // cannot happen as built: no vector before two slices
  FlowSample s;
  s.vx_pps = -r.ofx / *dt;
  s.vy_pps = -r.ofy / *dt;
  s.interval_s = *dt;
  ++open_.vectors;
  dist_sum_ += std::hypot(r.ofx, r.ofy);
  flow_sum_ += std::hypot(s.vx_pps, s.vy_pps);
  if (!scored) return;
  if (gt) {
    s.gx_pps = gt->vx;
    s.gy_pps = gt->vy;
    gt_sum_ += std::hypot(s.gx_pps, s.gy_pps);
  }
  acc_.add_vector(s, gt.has_value());
  if (on_flow) on_flow({e, corner, s});
}

}  // namespace edflow::metrics
