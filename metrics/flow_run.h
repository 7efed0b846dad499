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

#include "metrics/flow_scoring.h"
#include "reference/efast.h"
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
  ref::EfastConfig efast;
};

enum class CornerMode { Dense, Sfast, Efast };
CornerMode parse_corner_mode(const std::string& name);  // dense | sfast | efast
std::string to_string(CornerMode m);

class FlowRun : public FlowScoring {
 public:
  FlowRun(CornerMode mode, const PipelineConfig& cfg, OutlierRule rule = {});
  ~FlowRun();

  // One event, in stream order; gt is the true velocity there (nullopt:
  // no ground truth, the event still runs and counts for density).
  void process(const Event& e, std::optional<synth::Velocity> gt);
  uint64_t corners() const { return corners_; }
  // Vectors whose slice interval from edflow_reference differs from the one
  // metrics/slice_clock.h derives from the rotation events (should be 0).
  uint64_t interval_mismatches() const { return interval_mismatches_; }

 private:
  struct Pipeline;
  CornerMode mode_;
  std::unique_ptr<Pipeline> p_;
  uint64_t corners_ = 0;
  uint64_t interval_mismatches_ = 0;
};

}  // namespace edflow::metrics
