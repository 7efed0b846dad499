// ABMOF PE 1, DVSInterface (§6.4.3; HLS truncateStreamWithControl): takes
// the event and SFAST's corner flag (the select bit: non-corners skip the
// matching PEs but are still accumulated), samples the config register,
// and, in the thesis variant, skips flow when the input FIFO is at least
// half full (§3.2.5: the event is still accumulated).
#pragma once
#include "models/pe/abmof_cost.h"
#include "models/pe/edflow_context.h"
#include "models/pe/stage.h"
#include "sim/first_occurrence.h"

namespace edflow::pe {

class DvsInterface : public Stage<EdflowToken> {
 public:
  DvsInterface(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
               InFifo& in, OutFifo& out, EdflowContext& ctx)
      : Stage(n, clk, in, out), ctx_(ctx),
        selected_(stat_group().counter("selected", "events", "events sent to block matching")),
        skipped_(stat_group().counter("skipped_half_full", "events",
                                      "flow skipped: input FIFO at least half full (§3.2.5)")) {}

  uint64_t skipped() const { return skipped_.value(); }
  const sim::FirstOccurrence& first_skip() const { return first_skip_; }

 private:
  Cost process(EdflowToken& t, EdflowToken&) override {
    t.abmof_config = ctx_.abmof_regs.config.read(accepted_at(), t.e.index);
    t.matched = ctx_.abmof_config.match.dense || t.corner;
    if (t.matched && ctx_.abmof_timing.skip_when_half_full) {
      // This event plus what is still waiting behind it.
      const size_t level = input().level_at_reader(accepted_at()) + 1;
      if (2 * level >= input().depth()) {
        t.matched = false;
        t.skipped = true;
        ++skipped_;
        first_skip_.note(accepted_at(), t.e.index);
        sim::trace_instant(name(), "flow_skipped_half_full", accepted_at(), t.e.index);
      }
    }
    if (t.matched) ++selected_;
    return cost::dvs_interface();
  }
  EdflowContext& ctx_;
  sim::Counter& selected_;
  sim::Counter& skipped_;
  sim::FirstOccurrence first_skip_;
};

}  // namespace edflow::pe
