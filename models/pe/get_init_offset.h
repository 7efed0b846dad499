// HLS getInitOffsetForNextScale<s>WithSelect: the coarse-to-fine step
// (§6.4.3, "Block search"): the next scale's search area is centred on
// twice this scale's best offset plus its own initial offset.
#pragma once
#include "models/pe/abmof_cost.h"
#include "models/pe/edflow_context.h"
#include "models/pe/stage.h"
#include "reference/scale_matcher.h"

namespace edflow::pe {

class GetInitOffset : public Stage<EdflowToken> {
 public:
  GetInitOffset(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
                InFifo& in, OutFifo& out, EdflowContext& ctx, int scale)
      : Stage(n, clk, in, out), ctx_(ctx), scale_(scale) {}

 private:
  Cost process(EdflowToken& t, EdflowToken&) override {
    if (t.matched) {
      const auto s = static_cast<size_t>(scale_);
      ctx_.at(t.e);
      t.init[s - 1] = ref::get_init_offset_for_next_scale(t.match[s], t.init[s], &ctx_.log);
    }
    return cost::get_init_offset();
  }
  EdflowContext& ctx_;
  int scale_;
};

}  // namespace edflow::pe
