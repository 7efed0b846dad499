// EFAST PE rwSAE (HLS rwSAEStream<2>; rwSAEPerfectLoopStream in the EDFLOW
// Vivado project's EFAST_process_data): the only PE touching the timestamp
// surface (models/memory/efast_sae_memory.h). Pass 1 reads the 16 inner
// circle pixels, read_npc a cycle, then writes the event's timestamp
// (§4.3.2 Algorithm 1: SAE[pol][x][y] <- ts); pass 2 reads the 20 outer
// circle pixels when the inner circle held a streak, else takes one cycle.
// It runs the untimed EFAST step (reference/efast.h) for the event, whose
// circle decisions the later PEs carry on.
#pragma once
#include "models/pe/edflow_context.h"
#include "models/pe/efast_passes.h"
#include "models/pe/stage.h"

namespace edflow::pe {

class EfastRwSae : public Stage<EdflowToken> {
 public:
  EfastRwSae(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
             InFifo& in, OutFifo& out, EdflowContext& ctx)
      : Stage(n, clk, in, out), ctx_(ctx),
        reads_(stat_group().counter("sae_pixels_read", "words", "SAE reads of circle pixels")),
        writes_(stat_group().counter("sae_words_written", "words", "SAE timestamp writes")),
        outer_passes_(stat_group().counter("outer_passes", "events",
                                           "events whose second pass read the outer circle")),
        event_cycles_(stat_group().distribution("event_cycles", "cycles",
                                                "rwSAE cycles per event over both passes")) {}

 private:
  Cost process(EdflowToken& t, EdflowToken&) override {
    ctx_.at(t.e);
    t.efast = ctx_.efast->step(t.e.ev);
    const auto& tm = ctx_.efast_timing;
    const EfastPasses p = efast_passes(t.efast);
    const int npc = tm.read_npc;
    const uint64_t first = static_cast<uint64_t>((p.first + npc - 1) / npc) +
                           (t.efast.written ? static_cast<uint64_t>(tm.write_cycles.get()) : 0);
    const uint64_t second = p.second ? static_cast<uint64_t>((p.second + npc - 1) / npc) : 1;
    reads_ += static_cast<uint64_t>(p.first + p.second);
    writes_ += t.efast.written ? 1 : 0;
    outer_passes_ += p.second ? 1 : 0;
    const uint64_t c = std::max<uint64_t>(first, 1) + second;
    event_cycles_.sample(c);
    return {c, c};
  }
  EdflowContext& ctx_;
  sim::Counter& reads_;
  sim::Counter& writes_;
  sim::Counter& outer_passes_;
  sim::Distribution& event_cycles_;
};

}  // namespace edflow::pe
