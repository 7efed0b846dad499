// ABMOF PE 5, RowSummer (§6.4.3, Fig. 6.14; HLS accumulateStreamScale<s>):
// sums b column SADs into each block SAD and counts the valid pixels, one
// column of (2r+1) sums per step. Its function runs in ColSad (see there).
#pragma once
#include "models/pe/abmof_cost.h"
#include "models/pe/edflow_context.h"
#include "models/pe/stage.h"

namespace edflow::pe {

class RowSummer : public Stage<EdflowToken> {
 public:
  RowSummer(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
            InFifo& in, OutFifo& out, EdflowContext& ctx, int scale)
      : Stage(n, clk, in, out), ctx_(ctx), scale_(scale),
        adds_(stat_group().counter("adds", "ops", "column SADs added into block SADs")) {
    stat_group().declare_power({"abmof.row_summer", scale, {{"adds", "add16", ""}}, ""});
  }

 private:
  Cost process(EdflowToken& t, EdflowToken&) override {
    if (!t.matched) return cost::row_summer(ctx_.abmof_timing, scale_, false, 0);
    const int r = ctx_.abmof_timing.radius, b = ctx_.block(scale_);
    adds_ += static_cast<uint64_t>((2 * r + 1) * (2 * r + 1) * b);
    return cost::row_summer(ctx_.abmof_timing, scale_, true, ctx_.sad_iterations(scale_));
  }
  EdflowContext& ctx_;
  int scale_;
  sim::Counter& adds_;
};

}  // namespace edflow::pe
