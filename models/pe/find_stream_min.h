// ABMOF PE 6, FindStreamMin (§6.4.3, Fig. 6.15; HLS findStreamMinScale<s>):
// one column of block SADs per cycle against a running minimum (2r+1
// columns, plus the HLS loop overhead); its result leaves only when the
// last column is in. The minimum itself was computed in ColSad.
#pragma once
#include "models/pe/abmof_cost.h"
#include "models/pe/edflow_context.h"
#include "models/pe/stage.h"

namespace edflow::pe {

class FindStreamMin : public Stage<EdflowToken> {
 public:
  FindStreamMin(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
                InFifo& in, OutFifo& out, EdflowContext& ctx, int scale)
      : Stage(n, clk, in, out), ctx_(ctx), scale_(scale),
        compares_(stat_group().counter("compares", "ops", "block SADs compared")) {
    stat_group().declare_power({"abmof.find_stream_min", scale, {{"compares", "compare", ""}}, ""});
  }

 private:
  Cost process(EdflowToken& t, EdflowToken&) override {
    if (!t.matched) return cost::find_stream_min(ctx_.abmof_timing, false);
    const int r = ctx_.abmof_timing.radius;
    compares_ += static_cast<uint64_t>((2 * r + 1) * (2 * r + 1));
    (void)scale_;
    return cost::find_stream_min(ctx_.abmof_timing, true);
  }
  EdflowContext& ctx_;
  int scale_;
  sim::Counter& compares_;
};

}  // namespace edflow::pe
