// EFAST PE checkIdx (HLS checkIdx<4>: checkInnerIdx / checkOuterIdx;
// checkIdxGeneralV3_5 in EFAST_process_data): is there a contiguous arc of
// 3..6 inner (4..8 outer) pixels all ranked above the rest of the circle,
// i.e. newer than every other pixel (§4.2). check_npc start positions a
// trip; the loop runs to 20 / NPC + 1 trips and leaves one trip after the
// circle's last start.
#pragma once
#include "models/pe/edflow_context.h"
#include "models/pe/efast_passes.h"
#include "models/pe/stage.h"

namespace edflow::pe {

class EfastCheckIdx : public Stage<EdflowToken> {
 public:
  EfastCheckIdx(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
                InFifo& in, OutFifo& out, EdflowContext& ctx)
      : Stage(n, clk, in, out), ctx_(ctx),
        inner_streaks_(stat_group().counter("inner_streaks", "events",
                                            "events whose inner circle held a streak")) {}

 private:
  Cost process(EdflowToken& t, EdflowToken&) override {
    const EfastPasses p = efast_passes(t.efast);
    const int npc = ctx_.efast_timing.check_npc;
    const int bound = ref::kEfastOuterCircle / npc + 1;
    inner_streaks_ += t.efast.inner ? 1 : 0;
    const uint64_t c = efast_loop_trips(p.first, npc, bound) + efast_loop_trips(p.second, npc, bound);
    return {c, c};
  }
  EdflowContext& ctx_;
  sim::Counter& inner_streaks_;
};

}  // namespace edflow::pe
