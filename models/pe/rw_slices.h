// ABMOF PE 3, RWSlices (§6.4.3, Fig. 6.13; HLS rwSlicesScale<s>), one per
// scale: the only PE touching slice RAM. Adds the event to slice t at its
// scale, clears words of the spare slice (incremental clear, as built), and
// for a matched event reads the reference block RB from t-1 and the search
// area SA from t-2 column by column (b + 2r columns), streaming them on.
#pragma once
#include "models/pe/edflow_context.h"
#include "models/pe/stage.h"

namespace edflow::pe {

class RwSlices : public Stage<EdflowToken, PatchToken> {
 public:
  RwSlices(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
           sim::TimedFifo<EdflowToken>& in, sim::TimedFifo<PatchToken>& out, EdflowContext& ctx,
           int scale);

 private:
  Cost process(EdflowToken& t, PatchToken& out) override;
  EdflowContext& ctx_;
  int scale_;
  sim::Counter& words_read_;
  sim::Counter& words_written_;
  sim::Counter& words_cleared_;
};

}  // namespace edflow::pe
