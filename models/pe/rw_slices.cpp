#include "models/pe/rw_slices.h"

#include <algorithm>
#include <string>

#include "models/memory/multiscale_slice_memory.h"
#include "reference/multiscale_slices.h"

namespace edflow::pe {

namespace {

// The slice RAMs of the geometry the reference computes on (512 x 512 as
// built, slice_geometry.h), with the configured port mode.
memory::SliceRam slice_ram(const SliceMemoryTiming& m, const ref::SliceGeometry& g, int scale) {
  memory::SliceMemoryConfig c;
  c.sensor_width = g.width();
  c.sensor_height = g.height();
  c.ports = m.ports.get();
  return memory::MultiscaleSliceMemory(c).abmof_scale(scale);
}

}  // namespace

RwSlices::RwSlices(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
                   InFifo& in, OutFifo& out, EdflowContext& ctx, int scale)
    : Stage(n, clk, in, out),
      ctx_(ctx),
      scale_(scale),
      words_read_(stat_group().counter("words_read", "words", "slice BRAM words read")),
      words_written_(stat_group().counter("words_written", "words", "slice BRAM words written")),
      words_cleared_(stat_group().counter("words_cleared", "words", "spare-slice words cleared")),
      wait_cycles_(stat_group().counter("port_wait_cycles", "cycles",
                                        "cycles slice-RAM accesses waited for a free BRAM port")),
      conflicts_(stat_group().counter("port_conflicts", "accesses",
                                      "slice-RAM accesses that found their ports taken")),
      early_rotations_(stat_group().counter(
          "early_rotations", "rotations",
          "background clear: rotations before the spare slice was clean (taken dirty)")),
      dirty_words_(stat_group().counter("dirty_words", "words",
                                        "background clear: words left uncleared at those rotations")),
      stall_cycles_(stat_group().counter(
          "rotation_stall_cycles", "cycles",
          "background clear with stall_early_rotation: cycles rotations waited for the clear")) {
  // Only the scales that exist have slice RAM (abmof.scales).
  require(scale >= 0 && scale < ctx.abmof.scales(), "abmof.scales",
          "RWSlices of scale " + std::to_string(scale) + " but the ABMOF has " +
              std::to_string(ctx.abmof.scales()) + " scale(s)");
  const ref::SliceGeometry& geo = ctx.abmof.slices().geometry();
  const memory::SliceRam ram = slice_ram(ctx.memory, geo, scale);
  // [slice][x][word], partitioned on the slice: a bank is [1][x][word].
  width_ = ram.array.bank_dims().at(1);
  words_per_column_ = ram.array.bank_dims().at(2);
  height_ = words_per_column_ * 32;
  // The timed banks must be the slices the reference computes on.
  require(width_ == geo.width(scale) && words_per_column_ == geo.words_per_column(scale), "memory",
          "slice RAM layout differs from the reference's slices");
  banks_ = ram.array.make_banks();
  for (size_t b = 0; b < banks_.size(); ++b) {
    const std::string p = "slice" + std::to_string(b) + "_";
    auto& g = stat_group();
    bank_stats_.push_back({g.counter(p + "reads", "words", "words read from slice RAM " + std::to_string(b)),
                           g.counter(p + "writes", "words", "words written to slice RAM " + std::to_string(b)),
                           g.counter(p + "clears", "words", "words cleared in slice RAM " + std::to_string(b)),
                           g.counter(p + "wait_cycles", "cycles", "cycles accesses to it waited for a port"),
                           g.counter(p + "conflicts", "accesses", "accesses to it that waited")});
  }
  // Both ports write zeros at true dual port, the one write port otherwise.
  clear_words_per_cycle_ = ctx.memory.ports == memory::PortMode::TrueDual ? 2 : 1;
  if (ctx.memory.slice_clear == SliceClearMode::Background)
    clear_.emplace(ram.words_per_slice(), clear_words_per_cycle_, ctx.memory.stall_early_rotation);
}

int64_t RwSlices::address(int64_t col, int64_t row) const {
  // The BRAM address has log2(depth) bits: out-of-range indices wrap, as
  // in the hardware (the reference notes them as findings).
  const int64_t c = col & (width_ - 1), w = (row & (height_ - 1)) / 32;
  return c * words_per_column_ + w;
}

uint64_t RwSlices::serve(int slot, uint64_t cycle, memory::Access kind, int64_t addr) {
  auto& bank = banks_[static_cast<size_t>(slot & 3)];
  auto& st = bank_stats_[static_cast<size_t>(slot & 3)];
  const uint64_t at = bank.access(cycle, kind, addr);
  switch (kind) {
    case memory::Access::Read: ++st.reads, ++words_read_; break;
    case memory::Access::Write: ++st.writes, ++words_written_; break;
    case memory::Access::Clear: ++st.clears, ++words_cleared_; break;
  }
  if (at != cycle) {
    st.wait_cycles += at - cycle, wait_cycles_ += at - cycle;
    ++st.conflicts, ++conflicts_;
  }
  return at;
}

uint64_t RwSlices::read_column(int slot, uint64_t cycle, int64_t col, int64_t row0) {
  const uint64_t a = serve(slot, cycle, memory::Access::Read, address(col, row0));
  const uint64_t b = serve(slot, cycle, memory::Access::Read, address(col, row0 + 32));
  return std::max(a, b);
}

uint64_t RwSlices::rotate(const EdflowToken& t, uint64_t cycle) {
  // The new slice t is the old spare, which the state machine has been
  // clearing since the last rotation; the new spare is the old t-2.
  const int slot = t.step.slot;
  const memory::ClearCounts before = clear_->counts();
  const uint64_t at = clear_->rotate(cycle);
  const memory::ClearCounts& after = clear_->counts();
  if (before.rotations > 0) {  // the first spare was clean at reset
    auto& bank = banks_[static_cast<size_t>(slot & 3)];
    const uint64_t words = bank.release(at);
    bank_stats_[static_cast<size_t>(slot & 3)].clears += words;
    words_cleared_ += words;
    ctx_.abmof.clear_slice_words(scale_, static_cast<uint8_t>(slot), static_cast<int64_t>(words));
    if (after.early_rotations > before.early_rotations) {
      ++early_rotations_;
      dirty_words_ += after.dirty_words - before.dirty_words;
      ctx_.log.report(ref::Quirk::AbmofRotationBeforeClear);
    }
    if (at > cycle) {
      stall_cycles_ += at - cycle;
      ctx_.log.report(ref::Quirk::AbmofRotationStalledForClear);
    }
  }
  banks_[static_cast<size_t>((slot + 3) & 3)].hold(
      at, at + static_cast<uint64_t>(clear_->clear_cycles()), clear_words_per_cycle_);
  return at;
}

Cost RwSlices::process(EdflowToken& t, PatchToken& out) {
  const auto s = static_cast<size_t>(scale_);
  auto& work = t.result.work.scale[s];
  ctx_.at(t.e);
  const uint64_t start = accepted_at() / clock_domain().period();
  const uint64_t t0 = clear_ && t.step.rotated ? rotate(t, start) : start;
  ctx_.abmof.rw_slices(scale_, t.e.ev, t.step.slot, t.matched, &work);

  // One pipeline step per column (one step without matching). Step k
  // issues its accesses at t0 + k, or when the previous step got all of
  // its ports: a step that must share a port with itself stalls the
  // pipeline by a cycle (§6.4.3; two words per column on one port).
  const int slot = t.step.slot;
  const bool matched = t.matched;
  const int columns = matched ? ctx_.block(scale_) + 2 * ctx_.abmof_timing.radius : 0;
  const int steps = matched ? columns : 1;
  const int64_t h = ctx_.block(scale_) / 2 + ctx_.abmof_timing.radius;
  const ref::InitOffset init = t.init[s];
  const auto xs = static_cast<int64_t>((t.e.ev.x & 1023u) >> scale_);
  const auto ys = static_cast<int64_t>((t.e.ev.y & 1023u) >> scale_);
  // The reference's free-running clear counter after this event's clears.
  const int64_t counter = ctx_.abmof.slices().clear_counter(scale_);
  const int clears = work.words_cleared;
  uint64_t want = t0, end = t0, first = t0;
  int cleared = 0;
  for (int k = 0; k < steps; ++k) {
    uint64_t step_end = want;
    if (k == 0) {  // the event's word in slice t: read, then write a cycle later
      const uint64_t r = serve(slot, want, memory::Access::Read, address(xs, ys));
      end = std::max(end, serve(slot, r + 1, memory::Access::Write, address(xs, ys)));
      step_end = r;
    }
    // Incremental clear of the spare slice t+3: two words per step (as
    // built 2 per step exactly; any rest in the last step), at the
    // addresses of the reference's counter.
    for (int w = 0; (w < 2 || k == steps - 1) && cleared < clears; ++w, ++cleared) {
      const int64_t a = (counter - clears + cleared) & (banks_[0].spec().depth - 1);
      step_end = std::max(step_end, serve(slot + 3, want, memory::Access::Clear, a));
    }
    if (matched) {  // column k of RB (slice t-1) and of SA (t-2, moved by init)
      const uint64_t rb = read_column(slot + 1, want, xs - h + k, ys - h);
      const uint64_t sa = read_column(slot + 2, want, xs + init.dx - h + k, ys + init.dy - h);
      step_end = std::max({step_end, rb, sa});
      if (k == 0) first = step_end;
    }
    end = std::max(end, step_end);
    want = std::max(t0 + static_cast<uint64_t>(k) + 1, step_end + 1);
  }
  if (!matched) {
    const uint64_t c = end - start + 1 + static_cast<uint64_t>(ctx_.abmof_timing.rw_idle_overhead.get());
    return {c, c};
  }
  out.patch = ctx_.patches.make();  // out.t is t's handle (Stage)
  ctx_.abmof.read_patch(scale_, t.e.ev, t.step.slot, init, *out.patch);
  const uint64_t c = end - start + 1 + static_cast<uint64_t>(ctx_.abmof_timing.rw_overhead(scale_));
  const uint64_t lead = first - start + static_cast<uint64_t>(ctx_.abmof_timing.stream_lead.get());
  return {c, lead, true, true};
}

}  // namespace edflow::pe
