// SFAST PE finalCornerChecking (the Condition 2 shape check of §6.3.2, a PE
// of its own per §6.4.2.2): rejects streaks of 11 and arcs whose ends are
// too close in x or y; with both rings (thesis variant) also the inner test.
#pragma once
#include "models/pe/edflow_context.h"
#include "models/pe/sfast_cost.h"
#include "models/pe/stage.h"

namespace edflow::pe {

class FinalCornerChecking : public Stage<EdflowToken> {
 public:
  FinalCornerChecking(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
                      InFifo& in, OutFifo& out, EdflowContext& ctx)
      : Stage(n, clk, in, out), ctx_(ctx) {}

 private:
  Cost process(EdflowToken& t, EdflowToken&) override {
    t.corner = ctx_.sfast.final_corner_checking(t.sfast.outer, t.inner, &t.sfast);
    return cost::final_corner_checking(ctx_.sfast_timing);
  }
  EdflowContext& ctx_;
};

}  // namespace edflow::pe
