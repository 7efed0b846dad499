// EFAST PE sortedIdx (HLS convertInterface + sortedIdxStream<2>;
// sortedIdxStreamV3_5 in EFAST_process_data): the rank of each circle
// pixel's timestamp among the circle (how many pixels are older), rank_npc
// pixels a cycle. Its loop is bounded by the outer circle, ceil(20 / NPC)
// trips, and leaves one trip after a shorter circle: 9 + 10 cycles for an
// event tested on both circles at NPC 2, 9 + 1 for one whose inner circle
// held no streak.
#pragma once
#include "models/pe/edflow_context.h"
#include "models/pe/efast_passes.h"
#include "models/pe/stage.h"

namespace edflow::pe {

class EfastSortedIdx : public Stage<EdflowToken> {
 public:
  EfastSortedIdx(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
                 InFifo& in, OutFifo& out, EdflowContext& ctx)
      : Stage(n, clk, in, out), ctx_(ctx),
        compares_(stat_group().counter("compares", "ops",
                                       "32-bit timestamp comparisons (circle size squared)")) {
    // EFAST has no energy model yet (power/report_section.cpp refuses it);
    // its activity is declared all the same.
    stat_group().declare_power({"efast.sorted_idx", -1, {{"compares", "compare", ""}}, ""});
  }

 private:
  Cost process(EdflowToken& t, EdflowToken&) override {
    const EfastPasses p = efast_passes(t.efast);
    const int npc = ctx_.efast_timing.rank_npc;
    const int bound = (ref::kEfastOuterCircle + npc - 1) / npc;
    compares_ += static_cast<uint64_t>(p.first * p.first + p.second * p.second);
    const uint64_t c = efast_loop_trips(p.first, npc, bound) + efast_loop_trips(p.second, npc, bound);
    return {c, c};
  }
  EdflowContext& ctx_;
  sim::Counter& compares_;
};

}  // namespace edflow::pe
