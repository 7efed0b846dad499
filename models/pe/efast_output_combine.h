// EFAST PE combine (HLS feedbackStream + outputResult; feedbackInterleaveStage
// + combineOutputStream in EFAST_process_data): after pass 1 it sends the
// next stage back (outer circle or empty pass), after pass 2 it ANDs the two
// passes' flags into the corner flag that ABMOF's DVSInterface takes as its
// select bit, like SFAST's combineOutputStream. The EFAST IP has no
// AXI4-Lite registers (its HLS ports are streams only), so it does not
// write SFAST's status registers, and it passes every event on.
#pragma once
#include "models/pe/edflow_context.h"
#include "models/pe/stage.h"

namespace edflow::pe {

class EfastOutputCombine : public Stage<EdflowToken> {
 public:
  EfastOutputCombine(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
                     InFifo& in, OutFifo& out, EdflowContext& ctx)
      : Stage(n, clk, in, out), ctx_(ctx),
        corners_(stat_group().counter("corners", "events", "events flagged as corners")) {}

 private:
  Cost process(EdflowToken& t, EdflowToken&) override {
    t.corner = t.efast.corner;
    if (t.corner) ++corners_;
    const auto c = 2 * static_cast<uint64_t>(ctx_.efast_timing.combine_cycles.get());  // one per pass
    return {c, c};
  }
  EdflowContext& ctx_;
  sim::Counter& corners_;
};

}  // namespace edflow::pe
