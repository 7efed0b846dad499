#include "models/pe/rw_slices.h"

namespace edflow::pe {

RwSlices::RwSlices(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
                   sim::TimedFifo<EdflowToken>& in, sim::TimedFifo<PatchToken>& out,
                   EdflowContext& ctx, int scale)
    : Stage(n, clk, in, out),
      ctx_(ctx),
      scale_(scale),
      words_read_(stat_group().counter("words_read", "words", "slice BRAM words read")),
      words_written_(stat_group().counter("words_written", "words", "slice BRAM words written")),
      words_cleared_(stat_group().counter("words_cleared", "words", "spare-slice words cleared")) {}

Cost RwSlices::process(EdflowToken& t, PatchToken& out) {
  const auto s = static_cast<size_t>(scale_);
  auto& work = t.result.work.scale[s];
  ctx_.at(t.e);
  ctx_.abmof.rw_slices(scale_, t.e.ev, t.step.slot, t.matched, &work);
  words_read_ += work.words_read;
  words_written_ += work.words_written;
  words_cleared_ += work.words_cleared;
  if (!t.matched) {
    out.t = std::move(t);
    const auto c = static_cast<uint64_t>(ctx_.abmof_timing.rw_idle_cycles.get());
    return {c, c};
  }
  out.patch = std::make_unique<ref::MatchPatch>(ctx_.abmof.read_patch(scale_, t.e.ev, t.step.slot, t.init[s]));
  out.t = std::move(t);
  const int columns = ctx_.block(scale_) + 2 * ctx_.abmof_timing.radius;
  const auto c = static_cast<uint64_t>(columns + ctx_.abmof_timing.rw_overhead(scale_));
  return {c, static_cast<uint64_t>(ctx_.abmof_timing.stream_lead.get()), true, true};
}

}  // namespace edflow::pe
