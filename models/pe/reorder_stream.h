// ABMOF reOrderStreamScale<s> (HLS, scales 1 and 0; not in the thesis's
// Fig. 6.12): reorders the column stream for ColSad's NPC lanes. As built
// it is the slowest PE for a corner (100 cycles at scale 1, 88 at scale 0).
// Timing only: the pixels pass unchanged.
#pragma once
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
    if (!p.t->matched) return {1, 1};
    const uint64_t c = ctx_.sad_iterations(scale_) + static_cast<uint64_t>(ctx_.abmof_timing.reorder_overhead[scale_]);
    return {c, static_cast<uint64_t>(ctx_.abmof_timing.stream_lead.get()), true, true};
  }
  EdflowContext& ctx_;
  int scale_;
};

}  // namespace edflow::pe
