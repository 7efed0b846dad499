// ABMOF PE 7, DensityCheckAndFeedbackControl (§6.4.3; HLS
// feedbackAndCombineOutputStream): the density and SAD checks on every
// scale (three as built, abmof.scales), the vector 4 OF2 + 2 OF1 + OF0
// (sum 2^s OF_s over the scales there are), the feedback sums (and, in the
// thesis variant, the area-count threshold step), and the 11-bit result
// word (a rotation word wins over a corner's flow).
#pragma once
#include "models/pe/abmof_cost.h"
#include "models/pe/edflow_context.h"
#include "models/pe/stage.h"

namespace edflow::pe {

class DensityCheckAndFeedback : public Stage<EdflowToken> {
 public:
  DensityCheckAndFeedback(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
                          InFifo& in, OutFifo& out, EdflowContext& ctx);
  uint64_t valid() const { return valid_.value(); }

 private:
  Cost process(EdflowToken& t, EdflowToken&) override;
  void write_status(sim::Tick t, bool rotation);

  EdflowContext& ctx_;
  sim::Counter& valid_;
  sim::Counter& invalid_;
  sim::Counter& rotations_;
};

}  // namespace edflow::pe
