// ABMOF reOrderStreamScale<s> (HLS, scales 1 and 0; not in the thesis's
// Fig. 6.12): reorders the column stream for ColSad's NPC lanes. As built
// it is the slowest PE for a corner (100 cycles at scale 1, 88 at scale 0).
// Timing only: the pixels pass unchanged.
#pragma once
#include "models/pe/abmof_cost.h"
#include "models/pe/edflow_context.h"
#include "models/pe/stage.h"

namespace edflow::pe {

class ReorderStream : public Stage<PatchToken> {
 public:
  ReorderStream(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
                InFifo& in, OutFifo& out, EdflowContext& ctx, int scale)
      : Stage(n, clk, in, out), ctx_(ctx), scale_(scale) {}

 private:
  Cost process(PatchToken& p, PatchToken&) override {
    const bool m = p.t->matched;
    return cost::reorder_stream(ctx_.abmof_timing, scale_, m, m ? ctx_.sad_iterations(scale_) : 0);
  }
  EdflowContext& ctx_;
  int scale_;
};

}  // namespace edflow::pe
