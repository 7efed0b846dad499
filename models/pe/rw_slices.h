// ABMOF PE 3, RWSlices (§6.4.3, Fig. 6.13; HLS rwSlicesScale<s>), one per
// scale: the only PE touching its scale's slice RAM. Adds the event to
// slice t (a read-modify-write of the event's word), clears words of the
// spare slice (incremental clear, as built), and for a matched event reads
// the reference block RB from t-1 and the search area SA from t-2 column
// by column (b + 2r columns, two 128-bit words of 32 pixels each), streaming
// them on.
//
// Its cycles are those of its slice-RAM accesses: the four slices are
// separate BRAM banks (ARRAY_PARTITION complete on the slice index,
// models/memory/multiscale_slice_memory.h) and every access is served at
// the first cycle a port is free (memory.ports): by BramBank::access, or by
// the same arithmetic in closed form where it is proven (per event, not per
// word; memory.per_access_ports forces the former), plus
// the fitted overheads of edflow_timing.h for what is not memory access.
// With abmof.slice_clear=background the thesis's clear state machine
// (§6.4.1) holds the spare slice's write ports after each rotation; this PE
// owns the banks, so it accounts the clear itself, as a deterministic
// function of the time the rotation reaches it.
#pragma once
#include <optional>
#include <vector>

#include "models/memory/bram_bank.h"
#include "models/memory/slice_clear.h"
#include "models/pe/edflow_context.h"
#include "models/pe/stage.h"

namespace edflow::pe {

class RwSlices : public Stage<EdflowToken, PatchToken> {
 public:
  RwSlices(const sc_core::sc_module_name& n, const sim::ClockDomain& clk,
           InFifo& in, OutFifo& out, EdflowContext& ctx, int scale);

  const memory::BramBank& bank(int slice) const { return banks_.at(static_cast<size_t>(slice)); }

 private:
  struct BankStats {
    sim::Counter &reads, &writes, &clears, &wait_cycles, &conflicts;
  };
  // One event's slice-RAM work (process): the pipeline steps and words.
  struct Plan {
    int slot = 0;          // slice t
    uint64_t t0 = 0;       // cycle of step 0
    int steps = 1;         // b + 2r matched, 1 otherwise
    bool matched = false;  // RB and SA columns are read
    int clears = 0;        // spare-slice words cleared
    int64_t counter = 0;   // the reference's clear counter after them
    int64_t xs = 0, ys = 0, h = 0;
    ref::InitOffset init;
  };
  struct Schedule {
    uint64_t end = 0;    // last cycle an access was served
    uint64_t first = 0;  // cycle step 0 got all its ports
  };
  Cost process(EdflowToken& t, PatchToken& out) override;
  // Every access through BramBank::access (any port mode, holds).
  Schedule per_access(const Plan& p);
  // The same schedule in closed form where it is proven (no hold on the
  // banks touched, at most two clears a step); nullopt otherwise.
  std::optional<Schedule> closed_form(const Plan& p);
  // One word access to slice `slot` wanted at `cycle`; returns the cycle served.
  uint64_t serve(int slot, uint64_t cycle, memory::Access kind, int64_t address);
  // Counts n accesses to slice `slot` in the PE's statistics.
  void count(int slot, memory::Access kind, uint64_t n, uint64_t conflicts, uint64_t wait_cycles);
  // Two words of column col (rows row0 .. row0 + 31 wrap into two words).
  uint64_t read_column(int slot, uint64_t cycle, int64_t col, int64_t row0);
  // Background clear: the rotation to write slot `slot` reaches this scale
  // at `cycle`; returns the cycle it takes effect (later when stalling).
  uint64_t rotate_without_spare(int slot, uint64_t cycle);
  uint64_t rotate(const EdflowToken& t, uint64_t cycle);
  int64_t address(int64_t col, int64_t row) const;

  EdflowContext& ctx_;
  int scale_;
  int64_t width_ = 0;             // columns of a slice at this scale
  int64_t height_ = 0;            // rows (words_per_column_ x 32)
  int64_t words_per_column_ = 0;  // 128-bit words along y
  int clear_words_per_cycle_ = 1;
  uint64_t ports_per_kind_ = 2;  // ports a read, or a write, can use in a bank
  bool closed_form_ = false;     // not memory.per_access_ports
  uint64_t last_end_ = 0;        // the previous event's last access
  uint64_t events_ = 0;
  std::vector<memory::BramBank> banks_;  // one per slice slot
  std::vector<BankStats> bank_stats_;
  std::optional<memory::BackgroundClear> clear_;
  sim::Counter& words_read_;
  sim::Counter& words_written_;
  sim::Counter& words_cleared_;
  sim::Counter& wait_cycles_;
  sim::Counter& conflicts_;
  sim::Counter& early_rotations_;
  sim::Counter& dirty_words_;
  sim::Counter& stall_cycles_;
};

}  // namespace edflow::pe
