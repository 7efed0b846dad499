// Cycle costs of the EDFLOW PEs, declared once (STYLE.md 6). Defaults are
// the camera as built: the Vivado HLS 2018.1 estimates of the public
// sources (DESIGN.md "As built"), expressed through the thesis's formulas
// where one exists (§6.4.4: ColSad/RowSummer iterate (2r+1) ceil(b/NPC)
// times) plus a fixed per-PE overhead fitted to the HLS report. The thesis
// variant (thesis()) uses the formulas alone.
#pragma once
#include <array>

#include "common/param.h"
#include "common/param_array.h"
#include "models/memory/bram18k.h"

namespace edflow::pe {

struct SfastTiming {
  Param<int> pre_ii{5, "sfast.timing.pre_ii", "preProcessStream cycles per event (HLS II 5)", 1, 1000, Unit::cycles};
  Param<int> pre_rotation_ii{38, "sfast.timing.pre_rotation_ii",
                             "preProcessStream cycles on a rotation (32-step area reset)", 1, 10000, Unit::cycles};
  Param<int> rw_ii{7, "sfast.timing.rw_ii",
                   "rwSAE cycles per event: 7 pipelined steps as built; the thesis's 6 gives "
                   "its 16.6 Meps (§6.4.2)",
                   1, 1000, Unit::cycles};
  Param<int> npc{4, "sfast.timing.npc",
                 "ring pixels StreakRanker/StreakDetector handle per cycle (§6.4.2: 4 copies)", 1, 16, Unit::none, Hw::estimated};
  Param<int> condition2_cycles{1, "sfast.timing.condition2_cycles", "finalCornerChecking cycles", 1, 100, Unit::cycles};
  Param<int> combine_cycles{1, "sfast.timing.combine_cycles", "combineOutputStream cycles", 1, 100, Unit::cycles};

  template <class F>
  void visit(F&& f) const {
    f(pre_ii), f(pre_rotation_ii), f(rw_ii), f(npc), f(condition2_cycles), f(combine_cycles);
  }
};

struct AbmofTiming {
  // One value per ABMOF scale, fine (0) to coarse (2).
  using PerScale = ParamArray<int, 3>;
  Param<int> radius{3, "abmof.timing.radius",
                    "search radius r at every scale: 3 as built, and the simulated matcher's 7x7 "
                    "search; other radii are what-ifs of the resource estimate",
                    1, 7, Unit::pixels, Hw::estimate_only};
  Param<bool> sad_in_dsp{true, "abmof.sad_in_dsp",
                         "ColSad's |RB-TB| subtract bound to DSP48 (as built: AddSub_DSP), else LUTs",
                         false, true, Unit::none, Hw::estimated};
  Param<int> rotator_ii{5, "abmof.timing.rotator_ii", "rotateSliceAllScales cycles per event", 1, 1000, Unit::cycles};
  Param<int> rotator_rotation_ii{38, "abmof.timing.rotator_rotation_ii",
                                 "rotateSliceAllScales cycles on a rotation (area reset loop)", 1,
                                 10000, Unit::cycles};
  // rwSlices costs its slice-RAM accesses (RwSlices, port accounting) plus
  // these. As built: 2 cycles without matching (the read-modify-write of
  // the event's word), 37/25/18 = (b + 2r) column reads + o with it.
  Param<int> rw_idle_overhead{0, "abmof.timing.rw_idle_overhead",
                              "rwSlices cycles beyond its slice-RAM accesses for an event without "
                              "matching (as built 0: read, then write, of the event's word = 2)",
                              0, 100, Unit::cycles};
  PerScale rw_overhead{{6, 6, 5}, "abmof.timing.rw_overhead", "rwSlices extra cycles per scale", 0, 1000, Unit::cycles,
                       Hw::no, {"abmof.timing.rw_overhead_fine", "abmof.timing.rw_overhead_medium",
                                "abmof.timing.rw_overhead_coarse"}};
  // reOrderStream 88/100 = (2r+1) ceil(b/NPC) + o; absent in the thesis.
  // Unmodelled: no public source gives its buffer or logic apart from the
  // fitted ABMOF row (docs/power.md), so its removal cannot be priced.
  Param<bool> reorder{true, "abmof.timing.reorder", "reOrderStream PEs at scales 1 and 0 (as built)", false, true, Unit::none, Hw::unmodelled};
  // Scale 2 has no reOrderStream, so two elements.
  ParamArray<int, 2> reorder_overhead{{25, 9}, "abmof.timing.reorder_overhead",
                                      "reOrderStream extra cycles at scales 0 and 1", 0, 1000, Unit::cycles, Hw::no,
                                      {"abmof.timing.reorder_overhead_fine", "abmof.timing.reorder_overhead_medium"}};
  // colStreamToColSum 68/95/53 and accumulateStream 67/95/51.
  PerScale colsad_overhead{{5, 4, 4}, "abmof.timing.colsad_overhead", "ColSad extra cycles per scale", 0, 1000,
                           Unit::cycles, Hw::no, {"abmof.timing.colsad_overhead_fine", "abmof.timing.colsad_overhead_medium",
                                                  "abmof.timing.colsad_overhead_coarse"}};
  PerScale rowsum_overhead{{4, 4, 2}, "abmof.timing.rowsum_overhead", "RowSummer extra cycles per scale", 0, 1000,
                           Unit::cycles, Hw::no, {"abmof.timing.rowsum_overhead_fine", "abmof.timing.rowsum_overhead_medium",
                                                  "abmof.timing.rowsum_overhead_coarse"}};
  Param<int> findmin_overhead{8, "abmof.timing.findmin_overhead",
                              "FindStreamMin cycles beyond its 2r+1 columns (HLS: 15 at scale 2)", 0, 1000, Unit::cycles};
  Param<int> feedback_ii{8, "abmof.timing.feedback_ii",
                         "feedbackAndCombineOutputStream cycles per event (HLS: whole-IP II 8)", 1, 1000, Unit::cycles};
  Param<int> feedback_rotation_ii{11, "abmof.timing.feedback_rotation_ii",
                                  "feedbackAndCombineOutputStream cycles on a rotation (HLS 7-11)", 1, 1000, Unit::cycles};
  Param<int> stream_lead{3, "abmof.timing.stream_lead",
                         "cycles until a column-streaming PE's first column reaches the next PE", 1, 100, Unit::cycles};
  Param<bool> skip_when_half_full{false, "abmof.skip_when_half_full",
                                  "thesis §3.2.5: skip flow (still accumulate) when the input FIFO "
                                  "is at least half full; the as-built IP has no skipping",
                                  false, true, Unit::none, Hw::unmodelled};

  template <class F>
  void visit(F&& f) const {
    f(radius), f(sad_in_dsp), f(rotator_ii), f(rotator_rotation_ii), f(rw_idle_overhead), f(rw_overhead),
        f(reorder), f(reorder_overhead), f(colsad_overhead), f(rowsum_overhead), f(findmin_overhead),
        f(feedback_ii), f(feedback_rotation_ii), f(stream_lead), f(skip_when_half_full);
  }
};

// How the spare slice is emptied (§6.4.1): as built rwSlices clears a few
// words per event (incremental); the thesis's dedicated state machine
// clears the whole spare slice through both ports after each rotation
// (background, models/memory/slice_clear.h).
enum class SliceClearMode { Incremental, Background };

// The slice RAMs as RWSlices uses them (models/memory/multiscale_slice_memory.h).
struct SliceMemoryTiming {
  Param<memory::PortMode> ports{memory::PortMode::TrueDual, "memory.ports",
                                "BRAM port mode of the slice RAMs (as built true_dual, RAM_T2P); "
                                "RWSlices waits for a free port, so fewer ports cost cycles",
                                memory::PortMode::Single, memory::PortMode::TrueDual, Unit::none, Hw::estimated};
  Param<SliceClearMode> slice_clear{
      SliceClearMode::Incremental, "abmof.slice_clear",
      "incremental (as built: rwSlices clears 2 words per event and scale) or background "
      "(thesis §6.4.1: a state machine clears the spare slice after each rotation; supersedes "
      "abmof.clear)",
      SliceClearMode::Incremental, SliceClearMode::Background, Unit::none, Hw::unmodelled};
  Param<bool> stall_early_rotation{false, "abmof.stall_early_rotation",
                                   "background clear: a rotation before the clear finished waits "
                                   "for it (true) or takes the slice with its dirty words (false)",
                                   false, true};
  // Same results either way (tests/platform/slice_memory_test.cpp): the
  // closed form is the per-access path's arithmetic where no port can be
  // contended (rw_slices.cpp, RwSlices::closed_form).
  // The slice RAMs' layout beyond what the sensor and scales fix (§6.4.1);
  // the simulated slices are the as-built layout, so these are what-ifs of
  // the resource estimate.
  // Simulated: 4 and 3 (no spare: each rotation waits while the oldest
  // slice is cleared, slice_clear.h); 5 to 8 price the estimate only.
  Param<int> slices{4, "memory.slices",
                    "slices per scale: 4 (t, t-d1, t-d2 and the spare cleared meanwhile, as built; "
                    "§6.4.1) or 3 (no spare: each rotation waits for the clear of the oldest slice; "
                    "needs abmof.slice_clear=background); 5-8 for the resource estimate only",
                    3, 8, Unit::none, Hw::estimated};
  Param<int> bits_per_pixel{4, "memory.bits_per_pixel", "bits of one slice pixel count", 1, 16,
                            Unit::bits, Hw::estimate_only};
  Param<int> pixels_per_word{32, "memory.pixels_per_word",
                             "pixels packed along y in one slice RAM word (as built 32)", 1, 64,
                             Unit::pixels, Hw::estimate_only};
  Param<bool> sfast_copy{true, "memory.sfast_copy",
                         "SFAST keeps its own copy of the coarse scale (§6.4.1)", false, true,
                         Unit::none, Hw::estimate_only};
  Param<bool> per_access_ports{false, "memory.per_access_ports",
                               "RWSlices serves every slice-RAM access through the BRAM port "
                               "accounting (the simple, slow path) instead of the closed form "
                               "it uses where no port can be contended; same results (for tests)",
                               false, true};

  template <class F>
  void visit(F&& f) const {
    f(ports), f(slice_clear), f(stall_early_rotation), f(slices), f(bits_per_pixel),
        f(pixels_per_word), f(sfast_copy), f(per_access_ports);
  }
};

// Cycle costs of the EFAST corner PEs (chapter 4), from the loops of its
// HLS dataflow region (wzygzlm/hls_fastCorner parseEventsHW, the IP
// EFAST_process_data of EDFLOW_Vivado_prj): every event passes the region
// twice, first testing the inner circle (16 pixels), then the outer one
// (20 pixels) if the inner held a streak, else an empty pass. At the
// defaults that is 10 or 19 cycles in the slowest PE, the thesis's "either
// 100 ns or 200 ns (depending on the local context)" at 100 MHz (§4.4.3).
struct EfastTiming {
  Param<int> read_npc{2, "efast.timing.read_npc",
                      "SAE pixels rwSAE reads per cycle (HLS rwSAEStream<2>: a BRAM has at most "
                      "two ports, §4.3.3; at most the ports of efast.sae.ports)",
                      1, 2, Unit::none, Hw::unmodelled};
  Param<int> write_cycles{1, "efast.timing.write_cycles",
                          "rwSAE loop steps writing the event's timestamp (the inner pass's last "
                          "step)",
                          1, 100, Unit::cycles};
  Param<int> rank_npc{2, "efast.timing.rank_npc",
                      "circle pixels sortedIdxStream ranks per cycle (HLS sortedIdxStream<2>)", 1,
                      20, Unit::none, Hw::unmodelled};
  Param<int> check_npc{4, "efast.timing.check_npc",
                       "streak start positions checkIdx tests per cycle (HLS checkIdx<4>)", 1, 20, Unit::none, Hw::unmodelled};
  Param<int> combine_cycles{1, "efast.timing.combine_cycles",
                            "feedbackInterleaveStage / combineOutputStream cycles per pass", 1, 100, Unit::cycles};

  template <class F>
  void visit(F&& f) const {
    f(read_npc), f(write_cycles), f(rank_npc), f(check_npc), f(combine_cycles);
  }
};

struct EdflowFifoDepths {
  Param<int> ip_input{1024, "edflow.fifo.ip_input", "x/y/ts/pol FIFO into the IPs (as built 1024)", 1, 1 << 20, Unit::words, Hw::estimated};
  Param<int> ip_throttle{1001, "edflow.fifo.ip_throttle",
                         "level of the IP input FIFO above which the controller pauses (as built 1001)",
                         1, 1 << 20, Unit::words};
  Param<int> sfast_stream{10, "edflow.fifo.sfast_stream", "SFAST internal streams (as built 10)", 1, 1 << 16, Unit::words, Hw::estimated};
  Param<int> abmof_input{70, "edflow.fifo.abmof_input", "ABMOF packet stream (as built 70)", 1, 1 << 16, Unit::words, Hw::estimated};
  Param<int> abmof_event{30, "edflow.fifo.abmof_event",
                         "ABMOF per-event streams: select, offset, OFRet, miniSum (as built 30)", 1, 1 << 16, Unit::words, Hw::estimated};
  // Counted in events, not in the hardware's 20 column words, so no FIFO
  // size follows from it: unmodelled in the estimate.
  Param<int> abmof_column{2, "edflow.fifo.abmof_column",
                          "events in flight on a column stream (as built: 20 columns, less than "
                          "one event's 31, so one event plus the next one's first columns)",
                          1, 1 << 16, Unit::events, Hw::unmodelled};
  Param<int> output{20, "edflow.fifo.output", "ABMOF output stream (as built 20)", 1, 1 << 16, Unit::words, Hw::estimated};

  template <class F>
  void visit(F&& f) const {
    f(ip_input), f(ip_throttle), f(sfast_stream), f(abmof_input), f(abmof_event), f(abmof_column), f(output);
  }
};

}  // namespace edflow::pe

template <>
struct edflow::EnumNames<edflow::pe::SliceClearMode> {
  static constexpr std::array<const char*, 2> names{"incremental", "background"};
};
