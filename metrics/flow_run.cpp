#include "metrics/flow_run.h"

#include <cmath>
#include <stdexcept>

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
  ref::Efast efast;
  std::unique_ptr<ref::EdflowReference> edflow;
};

FlowRun::FlowRun(CornerMode mode, const PipelineConfig& cfg, OutlierRule rule)
    : FlowScoring(rule), mode_(mode) {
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
  on_event(e, mode_ == CornerMode::Dense || corner, r.rotation, k_before, p_->abmof_now().feedback().threshold());
  if (!r.valid) return;
  // The reference's interval (AbmofResult::slice_interval_us) is the one
  // used; the slice clock, computed from the rotation flags alone, must agree.
  const auto mine = clock().match_interval_s();
  const std::optional<double> dt =
      r.slice_interval_us > 0 ? std::optional<double>(r.slice_interval_us * 1e-6) : std::nullopt;
  if (!mine || !dt || std::abs(*mine - *dt) > 1e-9) ++interval_mismatches_;
  if (!dt) return;  // cannot happen as built: no vector before two slices
  on_vector(e, corner, r.ofx, r.ofy, *dt, gt);
}

}  // namespace edflow::metrics
