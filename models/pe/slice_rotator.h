// ABMOF PE 2, SliceRotator (§6.4.3; HLS rotateSliceAllScales): counts
// events per area and rotates the slices when an area reached k, or after
// the maximum slice duration; hands the rotation decision and the write
// slot on with the event (so every later PE uses the slot of its own
// event, however far ahead this PE runs).
#pragma once
#include "models/pe/abmof_cost.h"
#include "models/pe/edflow_context.h"
#include "models/pe/stage.h"

namespace edflow::pe {

class SliceRotator : public Stage<EdflowToken> {
 public:
  SliceRotator(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
               InFifo& in, OutFifo& out, EdflowContext& ctx)
      : Stage(n, clk, in, out), ctx_(ctx),
        rotations_(stat_group().counter("rotations", "events", "slice rotations")) {}

 private:
  Cost process(EdflowToken& t, EdflowToken&) override {
    ctx_.abmof.set_config(t.abmof_config);
    ctx_.at(t.e);
    t.step = ctx_.abmof.rotate_slice(t.e.ev);
    ctx_.abmof.prefetch(t.e.ev, t.step.slot, t.matched);
    t.slice_interval_us = ctx_.abmof.slice_interval_us(t.step.slot);
    if (t.step.rotated) {
      ++rotations_;
      sim::trace_instant(name(), "rotation", accepted_at(), t.e.index);
      const auto st = ctx_.abmof.status();
      ctx_.abmof_regs.delta_ts.write(st.delta_ts, accepted_at());
      ctx_.abmof_regs.area_threshold.write(st.area_threshold, accepted_at());
    }
    return cost::slice_rotator(ctx_.abmof_timing, t.step.rotated);
  }
  EdflowContext& ctx_;
  sim::Counter& rotations_;
};

}  // namespace edflow::pe
