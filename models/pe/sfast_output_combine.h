// SFAST PE combineOutputStream (HLS): the final corner flag (config bit 0
// forces every event to be a corner), filter mode (bit 1: only corners
// pass on) and the status counters, including the as-built doubled
// events-out count.
#pragma once
#include "models/pe/edflow_context.h"
#include "models/pe/sfast_cost.h"
#include "models/pe/stage.h"

namespace edflow::pe {

class SfastOutputCombine : public Stage<EdflowToken> {
 public:
  SfastOutputCombine(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
                     InFifo& in, OutFifo& out, EdflowContext& ctx)
      : Stage(n, clk, in, out), ctx_(ctx),
        corners_(stat_group().counter("corners", "events", "events flagged as corners")),
        filtered_(stat_group().counter("filtered", "events", "non-corners not passed on (filter mode)")) {}

 private:
  Cost process(EdflowToken& t, EdflowToken&) override {
    ctx_.sfast.set_config(t.sfast_config);
    ctx_.at(t.e);
    t.corner = ctx_.sfast.combine(t.corner, &t.sfast);
    const auto& st = ctx_.sfast.status();
    ctx_.sfast_regs.events_out.write(st.events_out, accepted_at());
    ctx_.sfast_regs.corners.write(st.corners, accepted_at());
    if (t.corner) ++corners_;
    if (!t.sfast.forwarded) ++filtered_;
    return cost::sfast_output_combine(ctx_.sfast_timing, t.sfast.forwarded);
  }
  EdflowContext& ctx_;
  sim::Counter& corners_;
  sim::Counter& filtered_;
};

}  // namespace edflow::pe
