// SFAST PE preProcessStream (HLS SFAST_process_data/preProcessStream):
// samples the config register for the event, runs SFAST's own copy of the
// area-count slice rotation and marks border events (§6.4.1). 5 cycles per
// event, 38 on a rotation (the 32-step area reset loop).
#pragma once
#include "models/pe/edflow_context.h"
#include "models/pe/sfast_cost.h"
#include "models/pe/stage.h"

namespace edflow::pe {

class SfastPreProcessStream : public Stage<EdflowToken> {
 public:
  SfastPreProcessStream(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
                        InFifo& in, OutFifo& out, EdflowContext& ctx)
      : Stage(n, clk, in, out), ctx_(ctx),
        rotations_(stat_group().counter("rotations", "events", "slice rotations")) {}

 private:
  Cost process(EdflowToken& t, EdflowToken&) override {
    t.sfast_config = ctx_.sfast_regs.config.read(accepted_at(), t.e.index);
    ctx_.sfast.set_config(t.sfast_config);
    ctx_.at(t.e);
    // Thesis (loop closed in hardware): ABMOF's feedback k is SFAST's area
    // threshold too, so both IPs rotate together, as in the reference.
    const auto& feedback = ctx_.abmof.feedback();
    if (feedback.closed_loop()) ctx_.sfast.set_area_threshold(feedback.threshold());
    t.sfast.pre = ctx_.sfast.pre_process(t.e.ev);
    t.sfast.work.rotated = t.sfast.pre.rotated;
    ctx_.sfast_regs.events_in.write(ctx_.sfast.status().events_in, accepted_at());
    if (t.sfast.pre.rotated) {
      ++rotations_;
      sim::trace_instant(name(), "rotation", accepted_at(), t.e.index);
    }
    return cost::sfast_pre_process(ctx_.sfast_timing, t.sfast.pre.rotated);
  }
  EdflowContext& ctx_;
  sim::Counter& rotations_;
};

}  // namespace edflow::pe
