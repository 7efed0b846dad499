// SFAST PE preProcessStream (HLS SFAST_process_data/preProcessStream):
// samples the config register for the event, runs SFAST's own copy of the
// area-count slice rotation and marks border events (§6.4.1). 5 cycles per
// event, 38 on a rotation (the 32-step area reset loop). Like the HLS, it
// updates the status of events in and of the area threshold k in use
// (glStatus.currentAreaCntThr, the console's 't').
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
        rotations_(stat_group().counter("rotations", "events", "slice rotations")),
        k_shown_(ctx.sfast.status().area_threshold) {}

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
    const auto& st = ctx_.sfast.status();
    ctx_.sfast_regs.events_in.write(st.events_in, accepted_at());
    // The HLS stores k on every event; only a change is visible on the bus.
    if (st.area_threshold != k_shown_) {
      k_shown_ = st.area_threshold;
      ctx_.sfast_regs.area_threshold.write(k_shown_, accepted_at());
    }
    if (t.sfast.pre.rotated) {
      ++rotations_;
      sim::trace_instant(name(), "rotation", accepted_at(), t.e.index);
    }
    return cost::sfast_pre_process(ctx_.sfast_timing, t.sfast.pre.rotated);
  }
  EdflowContext& ctx_;
  sim::Counter& rotations_;
  uint32_t k_shown_;  // the last k written to sfast.area_threshold (its reset value at first)
};

}  // namespace edflow::pe
