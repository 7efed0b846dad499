#include "models/pe/density_check_and_feedback.h"

namespace edflow::pe {

DensityCheckAndFeedback::DensityCheckAndFeedback(const sc_core::sc_module_name& n,
                                                 const sim::ClockDomain& clk,
                                                 InFifo& in, OutFifo& out, EdflowContext& ctx)
    : Stage(n, clk, in, out),
      ctx_(ctx),
      valid_(stat_group().counter("valid_vectors", "events", "matched events with a valid flow vector output (not on a rotation)")),
      invalid_(stat_group().counter("rejected", "events", "matched events rejected by the density/SAD checks")),
      rotations_(stat_group().counter("rotation_words", "events", "rotation words output")) {
  stat_group().declare_power({"abmof.density_check_and_feedback", -1, {{"valid_vectors", "flow_vectors", ""}}, ""});
}

void DensityCheckAndFeedback::write_status(sim::Tick t, bool rotation) {
  const auto st = ctx_.abmof.status();
  auto& r = ctx_.abmof_regs;
  r.vector_count.write(st.vector_count, t);
  r.radius_sum.write(st.radius_sum, t);
  if (rotation) r.feedback_threshold.write(st.feedback_threshold, t);
  r.average_target.write(st.average_target, t);
}

Cost DensityCheckAndFeedback::process(EdflowToken& t, EdflowToken&) {
  ctx_.abmof.set_config(t.abmof_config);
  ctx_.at(t.e);
  const ref::FlowDecision d =
      t.matched ? ctx_.abmof.decide(t.e.ev, t.match, t.init) : ref::FlowDecision{};
  t.result.scale = t.match;
  t.result.init = t.init;
  t.result.slice_interval_us = t.slice_interval_us;
  t.result.work.matched = t.matched;
  t.result.work.rotated = t.step.rotated;
  ctx_.abmof.feedback_and_output(d, t.step.rotated, &t.result);
  // A valid vector on a rotation's event is not output (the rotation word
  // wins, 0x7FE): it is counted as neither, as in the rows.
  if (t.matched) {
    if (t.result.valid) ++valid_;
    else if (!d.valid) ++invalid_;
  }
  if (t.step.rotated) ++rotations_;
  if (t.matched || t.step.rotated) write_status(accepted_at(), t.step.rotated);
  return cost::density_check_and_feedback(ctx_.abmof_timing, t.step.rotated);
}

}  // namespace edflow::pe
