// ABMOF PE 4, ColSad (§6.4.3, Fig. 6.13; HLS colStreamToColSumScale<s>):
// column SADs of RB against every shifted column of SA, NPC columns per
// cycle: (2r+1) ceil(b/NPC) iterations (§6.4.4; 63 at scale 0 with NPC 3).
//
// The scale's whole block match (ColSad, RowSummer, FindStreamMin) is
// computed here, once, by ref::ScaleMatcher; the next two PEs add only
// their timing. Carrying the (2r+1) b (2r+1) column SADs through two more
// FIFOs per event would cost more than it shows: the result is the same.
#pragma once
#include "models/pe/abmof_cost.h"
#include "models/pe/edflow_context.h"
#include "models/pe/stage.h"

namespace edflow::pe {

class ColSad : public Stage<PatchToken, EdflowToken> {
 public:
  ColSad(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
         InFifo& in, OutFifo& out, EdflowContext& ctx, int scale)
      : Stage(n, clk, in, out), ctx_(ctx), scale_(scale),
        sad_ops_(stat_group().counter("sad_ops", "ops", "4-bit absolute differences entering a block SAD")),
        sad_ops_computed_(stat_group().counter("sad_ops_computed", "ops",
                                               "absolute differences computed, with the NPC padding lanes")) {
    // Every lane computed costs its subtract (a DSP48) and its abs and
    // accumulate (LUTs), padding lanes too.
    stat_group().declare_power({"abmof.col_sad", scale,
                                {{"sad_ops_computed", "sad_dsp", ""}, {"sad_ops_computed", "sad_lut", ""}}, ""});
  }

 private:
  Cost process(PatchToken& p, EdflowToken&) override {
    const auto s = static_cast<size_t>(scale_);
    // Not matched: Stage hands the token on, the patch back to its pool.
    if (!p.t->matched) return cost::col_sad(ctx_.abmof_timing, scale_, false, 0);
    auto& work = p.t->result.work.scale[s];
    ctx_.at(p.t->e);
    p.t->match[s] = ctx_.abmof.matcher(scale_).match(*p.patch, &ctx_.log, &work);
    sad_ops_ += work.sad_ops;
    sad_ops_computed_ += work.sad_ops_computed;
    return cost::col_sad(ctx_.abmof_timing, scale_, true, ctx_.sad_iterations(scale_));
  }
  EdflowContext& ctx_;
  int scale_;
  sim::Counter& sad_ops_;
  sim::Counter& sad_ops_computed_;
};

}  // namespace edflow::pe
