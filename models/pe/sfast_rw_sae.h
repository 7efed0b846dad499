// SFAST PE rwSAE (HLS rwSAE; thesis: the slice memory controller of
// §6.4.2): writes the event into SFAST's own coarse slice copy, clears one
// word of the spare slice and reads the ring pixels from slice t-1 (2 per
// pipelined step). As built 7 steps per event; the thesis's 6.
#pragma once
#include "models/pe/edflow_context.h"
#include "models/pe/sfast_cost.h"
#include "models/pe/stage.h"

namespace edflow::pe {

class SfastRwSae : public Stage<EdflowToken> {
 public:
  SfastRwSae(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
             InFifo& in, OutFifo& out, EdflowContext& ctx)
      : Stage(n, clk, in, out), ctx_(ctx),
        ring_reads_(stat_group().counter("ring_pixels_read", "words", "BRAM reads of ring pixels")),
        writes_(stat_group().counter("words_written", "words", "event pixel read-modify-writes")),
        clears_(stat_group().counter("words_cleared", "words", "spare-slice words cleared")) {
    // A read-modify-write reads and writes the word.
    stat_group().declare_power({"sfast.rw_sae", -1,
                                {{"ring_pixels_read", "bram18k_read", "sfast_slice"},
                                 {"words_written", "bram18k_read", "sfast_slice"},
                                 {"words_written", "bram18k_write", "sfast_slice"},
                                 {"words_cleared", "bram18k_clear", "sfast_slice"}},
                                ""});
  }

 private:
  Cost process(EdflowToken& t, EdflowToken&) override {
    ctx_.at(t.e);
    t.outer = ctx_.sfast.rw_sae(t.sfast.pre, &t.inner, &t.sfast.work);
    t.sfast.work.checked = t.outer.size != 0;
    ring_reads_ += t.sfast.work.ring_pixels_read;
    writes_ += t.sfast.work.words_written;
    clears_ += t.sfast.work.words_cleared;
    return cost::sfast_rw_sae(ctx_.sfast_timing);
  }
  EdflowContext& ctx_;
  sim::Counter& ring_reads_;
  sim::Counter& writes_;
  sim::Counter& clears_;
};

}  // namespace edflow::pe
