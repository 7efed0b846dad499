#include "models/pe/rw_slices.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "models/memory/multiscale_slice_memory.h"
#include "models/pe/abmof_cost.h"
#include "reference/multiscale_slices.h"

namespace edflow::pe {

namespace {

// The slice RAMs of the geometry the reference computes on (512 x 512 as
// built, slice_geometry.h), with the configured port mode.
memory::SliceRam slice_ram(const SliceMemoryTiming& m, const ref::SliceGeometry& g, int scale) {
  memory::SliceMemoryConfig c;
  c.sensor_width = g.width();
  c.sensor_height = g.height();
  c.ports = m.ports;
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
  // Each word access enables every primitive of the scale's slice RAM word.
  stat_group().declare_power({"abmof.rw_slices", scale,
                              {{"words_read", "bram18k_read", "abmof_slice"},
                               {"words_written", "bram18k_write", "abmof_slice"},
                               {"words_cleared", "bram18k_clear", "abmof_slice"}},
                              ""});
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
  ports_per_kind_ = cost::slice_ports_per_kind(ctx.memory.ports);
  closed_form_ = !ctx.memory.per_access_ports;
  if (ctx.memory.slice_clear == SliceClearMode::Background)
    clear_.emplace(ram.words_per_slice(), clear_words_per_cycle_, ctx.memory.stall_early_rotation,
                   ctx.memory.slices > 3);
}

int64_t RwSlices::address(int64_t col, int64_t row) const {
  // The BRAM address has log2(depth) bits: out-of-range indices wrap, as
  // in the hardware (the reference notes them as findings).
  const int64_t c = col & (width_ - 1), w = (row & (height_ - 1)) / 32;
  return c * words_per_column_ + w;
}

uint64_t RwSlices::serve(int slot, uint64_t cycle, memory::Access kind, int64_t addr) {
  const uint64_t at = banks_[static_cast<size_t>(slot & 3)].access(cycle, kind, addr);
  count(slot, kind, 1, at != cycle ? 1 : 0, at - cycle);
  return at;
}

// Inlined into its callers, where kind (and mostly n) are constants: the
// closed form counts five kinds of access per event and scale.
[[gnu::always_inline]] inline void RwSlices::count(int slot, memory::Access kind, uint64_t n,
                                                   uint64_t conflicts, uint64_t wait_cycles) {
  // Nothing is added for n = 0: a windowed counter would open a window.
  auto& st = bank_stats_[static_cast<size_t>(slot & 3)];
  // Pe::count: a plain add unless stat windows are on (one flag for all).
  const auto add = [this](sim::Counter& c, uint64_t k) { sim::Pe::count(c, k); };
  if (n) switch (kind) {
      case memory::Access::Read: add(st.reads, n), add(words_read_, n); break;
      case memory::Access::Write: add(st.writes, n), add(words_written_, n); break;
      case memory::Access::Clear: add(st.clears, n), add(words_cleared_, n); break;
    }
  if (conflicts) {
    add(st.wait_cycles, wait_cycles), add(wait_cycles_, wait_cycles);
    add(st.conflicts, conflicts), add(conflicts_, conflicts);
  }
}

uint64_t RwSlices::read_column(int slot, uint64_t cycle, int64_t col, int64_t row0) {
  const uint64_t a = serve(slot, cycle, memory::Access::Read, address(col, row0));
  const uint64_t b = serve(slot, cycle, memory::Access::Read, address(col, row0 + 32));
  return std::max(a, b);
}

uint64_t RwSlices::rotate(const EdflowToken& t, uint64_t cycle) {
  const int slot = t.step.slot;
  if (!clear_->spare()) return rotate_without_spare(slot, cycle);
  // The new slice t is the old spare, which the state machine has been
  // clearing since the last rotation; the new spare is the old t-2.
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

// 3 slices: the slice t takes is the oldest (its slot in the reference's
// four holds what t-2 held: nothing else ever writes it), cleared through
// the write ports while the event waits; t-1 and t-2 are as with a spare.
uint64_t RwSlices::rotate_without_spare(int slot, uint64_t cycle) {
  const uint64_t at = clear_->rotate(cycle);
  auto& bank = banks_[static_cast<size_t>(slot & 3)];
  bank.hold(cycle, at, clear_words_per_cycle_);
  const uint64_t words = bank.release(at);
  bank_stats_[static_cast<size_t>(slot & 3)].clears += words;
  words_cleared_ += words;
  ctx_.abmof.clear_slice_words(scale_, static_cast<uint8_t>(slot), static_cast<int64_t>(words));
  stall_cycles_ += at - cycle;
  return at;
}

RwSlices::Schedule RwSlices::per_access(const Plan& p) {
  // One pipeline step per column (one step without matching). Step k
  // issues its accesses at t0 + k, or when the previous step got all of
  // its ports: a step that must share a port with itself stalls the
  // pipeline by a cycle (§6.4.3; two words per column on one port).
  const int64_t depth_mask = banks_[0].spec().depth - 1;
  uint64_t want = p.t0, end = p.t0, first = p.t0;
  int cleared = 0;
  for (int k = 0; k < p.steps; ++k) {
    uint64_t step_end = want;
    if (k == 0) {  // the event's word in slice t: read, then write a cycle later
      const uint64_t r = serve(p.slot, want, memory::Access::Read, address(p.xs, p.ys));
      end = std::max(end, serve(p.slot, r + 1, memory::Access::Write, address(p.xs, p.ys)));
      step_end = r;
    }
    // Incremental clear of the spare slice t+3: two words per step (as
    // built 2 per step exactly; any rest in the last step), at the
    // addresses of the reference's counter.
    for (int w = 0; (w < 2 || k == p.steps - 1) && cleared < p.clears; ++w, ++cleared) {
      const int64_t a = (p.counter - p.clears + cleared) & depth_mask;
      step_end = std::max(step_end, serve(p.slot + 3, want, memory::Access::Clear, a));
    }
    if (p.matched) {  // column k of RB (slice t-1) and of SA (t-2, moved by init)
      const uint64_t rb = read_column(p.slot + 1, want, p.xs - p.h + k, p.ys - p.h);
      const uint64_t sa =
          read_column(p.slot + 2, want, p.xs + p.init.dx - p.h + k, p.ys + p.init.dy - p.h);
      step_end = std::max({step_end, rb, sa});
      if (k == 0) first = step_end;
    }
    end = std::max(end, step_end);
    want = std::max(p.t0 + static_cast<uint64_t>(k) + 1, step_end + 1);
  }
  return {end, first};
}

std::optional<RwSlices::Schedule> RwSlices::closed_form(const Plan& p) {
  // per_access() worked out. The four slots are four banks; each access
  // kind has P ports in a bank (2 at true dual port; 1 at single port, and
  // at simple dual: one read port, one write port). In one step a bank gets
  // at most two accesses, all of one kind: two clears of t+3, two words of
  // a column of t-1 and of t-2; the event's word in t is read at step 0
  // and written a cycle after the read, alone. So a bank's two accesses
  // take ceil(2 / P) cycles, the second waiting a cycle when P = 1, and
  // every step takes the same D cycles: ceil(2 / P) when matched (the
  // column words), ceil(clears / P) otherwise (the one step's clears,
  // at least 1). As built the clears are 2 per step (none with a full or
  // background clear); more than two in a step would queue, which is left
  // to per_access.
  //
  // No access of an earlier event can take a port here: an event's
  // accesses all lie in [t0, end], its II is end - start + 1 plus a
  // non-negative overhead, and Stage::step retires it for at least that
  // II, so the next event starts after this one's end. A hold (background
  // clear) is not part of that argument: a touched bank held during the
  // event takes the per-access path.
  if (!closed_form_) return std::nullopt;
  // The argument above, checked: were it broken (a change to Stage's
  // retire), the closed form would miss port conflicts with the previous
  // event, which the per-access ring would see.
  if (p.t0 <= last_end_ && events_ > 0)
    throw std::logic_error(std::string(name()) + ": an event starts at cycle " +
                           std::to_string(p.t0) + ", before the previous one's slice-RAM "
                           "accesses ended (" + std::to_string(last_end_) +
                           "); the closed-form port accounting needs memory.per_access_ports=true");
  const uint64_t steps = static_cast<uint64_t>(p.steps);
  const uint64_t clears = static_cast<uint64_t>(p.clears);
  if (clears > 2 * steps) return std::nullopt;
  const uint64_t ports = ports_per_kind_;
  // The write of step 0, or the last step (abmof_cost.h, shared with the re-timer).
  const cost::SliceSchedule rel = cost::rw_slices_schedule(steps, clears, p.matched, ports);
  const uint64_t end = p.t0 + rel.end;
  // Only the background clear holds a bank (rotate).
  const auto held = [&](int slot) {
    return banks_[static_cast<size_t>(slot & 3)].held_during(p.t0, end);
  };
  if (clear_ && (held(p.slot) || (clears && held(p.slot + 3)) ||
                 (p.matched && (held(p.slot + 1) || held(p.slot + 2)))))
    return std::nullopt;

  // A step's second access to a bank waits a cycle at one port.
  const auto add = [&](int slot, memory::Access kind, uint64_t n, uint64_t pairs) {
    const uint64_t waits = ports == 1 ? pairs : 0;
    banks_[static_cast<size_t>(slot & 3)].account(kind, n, waits, waits);
    count(slot, kind, n, waits, waits);
  };
  add(p.slot, memory::Access::Read, 1, 0);
  add(p.slot, memory::Access::Write, 1, 0);
  add(p.slot + 3, memory::Access::Clear, clears, clears / 2);  // two a step from step 0
  if (p.matched) {
    add(p.slot + 1, memory::Access::Read, 2 * steps, steps);  // two words a column
    add(p.slot + 2, memory::Access::Read, 2 * steps, steps);
  }
  return Schedule{end, p.t0 + rel.first};  // step 0 got its ports
}

Cost RwSlices::process(EdflowToken& t, PatchToken& out) {
  const auto s = static_cast<size_t>(scale_);
  auto& work = t.result.work.scale[s];
  ctx_.at(t.e);
  const uint64_t start = accepted_at() / clock_domain().period();
  Plan p;
  p.t0 = clear_ && t.step.rotated ? rotate(t, start) : start;
  ctx_.abmof.rw_slices(scale_, t.e.ev, t.step.slot, t.matched, &work);

  p.slot = t.step.slot;
  p.matched = t.matched;
  p.steps = p.matched ? ctx_.block(scale_) + 2 * ctx_.abmof_timing.radius : 1;
  p.h = ctx_.block(scale_) / 2 + ctx_.abmof_timing.radius;
  p.init = t.init[s];
  p.xs = static_cast<int64_t>((t.e.ev.x & 1023u) >> scale_);
  p.ys = static_cast<int64_t>((t.e.ev.y & 1023u) >> scale_);
  // The reference's free-running clear counter after this event's clears.
  p.counter = ctx_.abmof.slices().clear_counter(scale_);
  p.clears = work.words_cleared;
  const std::optional<Schedule> fast = closed_form(p);
  const Schedule sched = fast ? *fast : per_access(p);
  last_end_ = sched.end;
  ++events_;

  const cost::SliceSchedule rel{sched.end - start, sched.first - start};
  if (p.matched) {
    out.patch = ctx_.patches.reuse();  // out.t is t's handle (Stage); read_patch refills it
    ctx_.abmof.read_patch(scale_, t.e.ev, t.step.slot, p.init, *out.patch);
  }
  return cost::rw_slices(ctx_.abmof_timing, scale_, p.matched, rel);
}

}  // namespace edflow::pe
