#include "metrics/flow_run.h"

#include <cmath>
#include <stdexcept>

#include "metrics/efast.h"
#include "reference/abmof_as_built.h"
#include "reference/sfast_as_built.h"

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

struct FlowRun::Pipeline {
  explicit Pipeline(const PipelineConfig& c) : abmof(c.abmof), sfast(c.sfast), efast(c.efast) {}
  ref::AbmofAsBuilt abmof;
  ref::SfastAsBuilt sfast;
  Efast efast;
  int sfast_k = -1;  // area threshold last written to SFAST's config register
};

FlowRun::FlowRun(CornerMode mode, const PipelineConfig& cfg, OutlierRule rule)
    : mode_(mode), acc_(rule) {
  PipelineConfig c = cfg;
  c.abmof.match.dense = mode == CornerMode::Dense;
  p_ = std::make_unique<Pipeline>(c);
}

FlowRun::~FlowRun() = default;

void FlowRun::process(const Event& e, std::optional<synth::Velocity> gt) {
  bool corner = true;
  if (mode_ == CornerMode::Sfast) {
    // With the feedback loop closed in ABMOF, SFAST must rotate with the same
    // k, or its slices drift from ABMOF's; the firmware does this through
    // SFAST's config register (bit 3: area threshold from bits 23:8).
    const int k = p_->abmof.rotator().area_threshold();
    if (k != p_->sfast_k) {
      p_->sfast.set_config(0x8u | (static_cast<uint32_t>(k) << 8));
      p_->sfast_k = k;
    }
    corner = p_->sfast.process(e).corner;
  } else if (mode_ == CornerMode::Efast) {
    corner = p_->efast.process(e);
  }
  const int k_before = p_->abmof.rotator().area_threshold();
  const ref::AbmofResult r = p_->abmof.process(e, corner);
  corners_ += (mode_ != CornerMode::Dense && corner) ? 1 : 0;
  if (auto closed = clock_.on_event(e.t_us, r.rotation)) {
    open_.span = *closed;
    open_.k = k_before;  // the k that ended it, before this rotation's step
    open_.feedback_k = p_->abmof.feedback().threshold();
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
  const auto dt = clock_.match_interval_s();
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
