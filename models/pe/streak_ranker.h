// SFAST PE StreakRanker (§6.4.2, Fig. 6.10; HLS sortedIdx): the rank of
// each ring pixel's count, NPC pixels per cycle (4 copies as built), so 3
// cycles for the 12-pixel outer ring. Border events (nothing to check)
// pass in one cycle.
#pragma once
#include "models/pe/edflow_context.h"
#include "models/pe/sfast_cost.h"
#include "models/pe/stage.h"
#include "reference/sfast_ranker.h"

namespace edflow::pe {

class StreakRanker : public Stage<EdflowToken> {
 public:
  StreakRanker(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
               InFifo& in, OutFifo& out, EdflowContext& ctx)
      : Stage(n, clk, in, out), ctx_(ctx),
        compares_(stat_group().counter("compares", "ops", "4-bit comparisons (ring size squared)")) {
    stat_group().declare_power({"sfast.streak_ranker", -1, {{"compares", "compare", ""}}, ""});
  }

 private:
  Cost process(EdflowToken& t, EdflowToken&) override {
    t.ranks = ref::rank_ring(t.outer);
    compares_ += static_cast<uint64_t>(t.outer.size) * t.outer.size;
    return cost::streak_ranker(ctx_.sfast_timing, t.outer.size);
  }
  EdflowContext& ctx_;
  sim::Counter& compares_;
};

}  // namespace edflow::pe
