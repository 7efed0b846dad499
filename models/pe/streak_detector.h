// SFAST PE StreakDetector (§6.4.2, Fig. 6.11; HLS checkIdx): the longest
// contiguous streak of top-ranked ring pixels whose minimum exceeds the
// rest's maximum by the threshold, NPC start positions per cycle.
#pragma once
#include "models/pe/edflow_context.h"
#include "models/pe/stage.h"
#include "models/pe/sfast_cost.h"

namespace edflow::pe {

class StreakDetector : public Stage<EdflowToken> {
 public:
  StreakDetector(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
                 InFifo& in, OutFifo& out, EdflowContext& ctx)
      : Stage(n, clk, in, out), ctx_(ctx) {}

 private:
  Cost process(EdflowToken& t, EdflowToken&) override {
    ctx_.sfast.set_config(t.sfast_config);
    ctx_.sfast.apply_threshold_config();
    t.sfast.outer = ctx_.sfast.check_idx(t.ranks);
    ctx_.sfast_regs.threshold.write(static_cast<uint32_t>(ctx_.sfast.threshold()), accepted_at());
    return cost::streak_detector(ctx_.sfast_timing, t.outer.size);
  }
  EdflowContext& ctx_;
};

}  // namespace edflow::pe
