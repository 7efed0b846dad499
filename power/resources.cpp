// The LUT/FF formulas, in LUT6/FF units before the per-IP factor. Symbols per
// scale s: b block side, P = NPC, n = 2r+1 offsets per axis, c = b + 2r
// pixels per column read. Each term names the hardware it stands for
// (abmofAccel.cpp / sfast.cpp structure, §6.4.2-6.4.3); the counts are
// first-order (a w-bit adder = w LUTs, a 4:1 mux = 1 LUT per bit, a 64:1
// mux = 16 LUTs per bit) and the factor fitted to Table 6.5 absorbs the
// rest (carry chains, control, HLS overheads). A factor far from 1 would
// mean a missing structure, so the fit is checked to stay in [0.5, 2].
#include "power/resources.h"
#include "power/stream_fifos.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace edflow::power {

using memory::map_to_bram18k;
using memory::PortMode;

int DesignConfig::block(int scale) const {
  return match.block[static_cast<size_t>(std::min(scale, 2))];
}
int DesignConfig::npc(int scale) const {
  return match.npc[static_cast<size_t>(std::min(scale, 2))];
}

Resources& Resources::operator+=(const Resources& o) {
  lut += o.lut, ff += o.ff, bram18k += o.bram18k, dsp += o.dsp;
  return *this;
}

namespace {

struct AbmofParts {
  Resources rw_slices, col_sad, row_summer, find_stream_min, control;
};

AbmofParts abmof_parts(const DesignConfig& cfg) {
  AbmofParts p;
  const double n = 2.0 * cfg.search_radius + 1;
  const double word = cfg.memory.bits_per_pixel * cfg.memory.pixels_per_word;  // 128
  for (int s = 0; s < cfg.memory.scales; ++s) {
    const double b = cfg.block(s), P = cfg.npc(s), c = b + 2.0 * cfg.search_radius;
    const double lanes = P * n * b;  // column-SAD pixel lanes working each cycle
    // rwSlices: RB and TB columns cut out of two concatenated words by a
    // 64:1 pixel shifter (2 x c pixels x 4 bits x 16 LUTs); 4:1 slice-select
    // muxes on the 5 words read per step (RMW, RB pair, TB pair); the
    // read-modify-write of the event pixel (extract 32, insert 128, +1).
    p.rw_slices.lut += 2 * c * cfg.memory.bits_per_pixel * 16 + 5 * word + 170;
    p.rw_slices.ff += 2 * c * cfg.memory.bits_per_pixel * 2 + 5 * word;
    // ColSad: per lane abs of a 5-bit difference (5) and its share of the
    // column adder tree to 16 bits (6); +5 when the subtract is in LUTs;
    // zero counts: OR of each pixel (2c) and RB&TB overlap popcounts (2nb).
    p.col_sad.lut += lanes * (cfg.sad_in_dsp ? 11 : 16) + P * (2 * c + 2 * n * b);
    p.col_sad.ff += lanes * 8;
    // The subtract bound to a DSP48 (sadScale<s>: AddSub_DSP), one per lane.
    if (cfg.sad_in_dsp) p.col_sad.dsp += static_cast<int64_t>(lanes);
    // RowSummer: n x n block-SAD accumulators (16 bit) and two valid-pixel
    // counters each: 9 bits as built (match.valid_count_9bit), else wide
    // enough for b^2.
    const double vbits = cfg.match.valid_count_9bit ? 9.0 : std::ceil(std::log2(b * b + 1));
    p.row_summer.lut += n * n * (16 + 2 * vbits);
    p.row_summer.ff += n * n * (16 + 2 * vbits);
    // FindStreamMin: n 16-bit compares and the running minimum and offset.
    p.find_stream_min.lut += n * 20;
    p.find_stream_min.ff += n * 21;
    // Per-scale stage FSMs and stream handshakes.
    p.control.lut += 500;
    p.control.ff += 300;
  }
  // DVSInterface, SliceRotator (32 x 32 area counters of 16 bits in LUTRAM:
  // 256 LUTs, and its reset loop), feedback, AXI4-Lite slave and status.
  p.control.lut += 2000;
  p.control.ff += 1500;
  // Assumption: 4 DSPs in feedbackAndCombineOutputStream (dx^2, dy^2, the
  // k*3 step, (ofx+21)*43): the 669 - 665 of Table 6.5 beside the SADs.
  p.control.dsp += 4;
  // Slice RAMs belong to rwSlices (the only PE touching them, §6.4.3).
  const memory::MultiscaleSliceMemory mem(cfg.memory);
  p.rw_slices.bram18k = mem.abmof_bram18k();
  p.control += stream_fifo_delta(cfg, true);  // its streams away from the as-built depths
  return p;
}

struct SfastParts {
  Resources rw_sae, ranker, detector, condition2, pre_process, control;
};

SfastParts sfast_parts(const DesignConfig& cfg) {
  SfastParts p;
  const double R = cfg.sfast_ring, P = cfg.sfast_npc, L = R - 3;  // streak lengths 3..R-1
  const double word = cfg.memory.bits_per_pixel * cfg.memory.pixels_per_word;
  // rwSAE: 2 ring pixels a step (slice mux 128 + pixel select 32 each),
  // RMW path 170, clear address 50; ring registers over the 7 steps.
  p.rw_sae.lut = 2 * (word + 32) + 170 + 50;
  p.rw_sae.ff = 2 * word * 2 + R * cfg.memory.bits_per_pixel * 7;
  // StreakRanker: per copy R 4-bit compares (2 LUTs), a popcount to a rank
  // (8) and the cycle-shift read (16), §6.4.2.1.
  p.ranker.lut = P * (2 * R + 8 + 16);
  p.ranker.ff = P * 2 * R * cfg.memory.bits_per_pixel;
  // StreakDetector: per copy R x L rank conditions, their AND trees (2RL),
  // the threshold check (8R) and the longest-streak select (50).
  p.detector.lut = P * (R * L + 2 * R * L + 8 * R + 50);
  p.detector.ff = P * R * L;
  p.condition2.lut = 150;  // "a few logic gates" (§6.4.2.2)
  p.condition2.ff = 100;
  // preProcessStream: area counters in LUTRAM (1024 x 16 bit / 64) + border logic.
  p.pre_process.lut = 256 + 200;
  p.pre_process.ff = 200;
  // Status counters (3 x 64 bit), AXI4-Lite slave, stream FIFOs (SRL) and FSMs.
  p.control.lut = 500 + 540;
  p.control.ff = 3 * 64 + 256 + 500;
  const memory::MultiscaleSliceMemory mem(cfg.memory);
  p.rw_sae.bram18k = mem.sfast_bram18k();
  p.control += stream_fifo_delta(cfg, false);  // its streams away from the as-built depths
  return p;
}

Resources sum(std::initializer_list<Resources> parts) {
  Resources r;
  for (auto& x : parts) r += x;
  return r;
}

void scale(Resources& r, double lut, double ff) { r.lut *= lut, r.ff *= ff; }

}  // namespace

Resources abmof_raw(const DesignConfig& cfg) {
  const auto p = abmof_parts(cfg);
  return sum({p.rw_slices, p.col_sad, p.row_summer, p.find_stream_min, p.control});
}

Resources sfast_raw(const DesignConfig& cfg) {
  const auto p = sfast_parts(cfg);
  return sum({p.rw_sae, p.ranker, p.detector, p.condition2, p.pre_process, p.control});
}

// Every memory the public sources show on the AER path (docs/power.md,
// "AER BRAM18K: 9 against 10"):
// - testAERDVSSM (the DAVIS logic, §5.3.3): DVSAERStateMachine writes the
//   dvsAerFifo (EVENT_WIDTH = 15 bits; depth DVSAER_FIFO_SIZE, whose
//   Settings_DAVIS346b.vhd is not public: 2048 here), the
//   MultiplexerStateMachine reads it; its APS, IMU and external-input FIFO
//   ports are tied off and the USB logic FIFO is commented out;
// - EVMUXDataToXYTSStream: HLS, no RAM (HLS_SYN_MEM=0 in its RTL);
// - the four fifo_generator FIFOs of the block design (brd_bd.tcl) into
//   SFAST: x and y 1024 x 16, ts 1024 x 64, pol 1024 x 8.
// Not in the AER row: the USB FIFO (below).
std::vector<AerMemory> aer_memories(const DesignConfig& cfg) {
  std::vector<AerMemory> out{{"dvs_fifo", cfg.dvs_fifo_depth, cfg.aer_fifo_width},
                             {"x_fifo", cfg.ip_fifo_depth, 16},
                             {"y_fifo", cfg.ip_fifo_depth, 16},
                             {"ts_fifo", cfg.ip_fifo_depth, 64},
                             {"pol_fifo", cfg.ip_fifo_depth, 8}};
  for (auto& m : out) m.bram18k = map_to_bram18k(m.depth, m.width, PortMode::SimpleDual).primitives();
  return out;
}

// The USB FIFO (the block design's fifo_generator_0, 16384 x 16 bits in at
// 100 MHz, 8 out at 60 MHz: 16 BRAM18K by the same rule, on its 16-bit write
// side) alone exceeds Table 6.5's AER row, so the thesis does not count it
// there (docs/power.md). The table lists it on its own row, which total()
// leaves out so the total stays Table 6.5's; block RAM only (its control
// logic is in no public figure).
AerMemory usb_fifo(const DesignConfig& cfg) {
  AerMemory m{"usb_fifo", cfg.usb_fifo_depth, 16};
  m.bram18k = map_to_bram18k(m.depth, m.width, PortMode::SimpleDual).primitives();
  return m;
}

// Looked for in the thesis (Tables 4.3, 6.5, §6.4, A.5) and the public
// EDFLOW HLS sources (abmofAccel.cpp and its siblings: C++ only, no
// synthesis report is published).
const std::vector<UnmodelledPart>& unmodelled_parts() {
  static const std::vector<UnmodelledPart> parts{
      {"abmof.reorder_stream",
       "LUT/FF of reOrderStreamScale0/1 (abmof.timing.reorder) are not modelled: the thesis gives ABMOF's "
       "total only (Table 6.5) and the HLS sources no synthesis report. As built they are inside that total, "
       "so the factor fitted to Table 6.5 absorbs them; with abmof.timing.reorder=false the estimate does "
       "not drop them",
       false},
      {"efast",
       "LUT/FF of EFAST in SFAST's place (edflow.corner_detector=efast) are not modelled: the thesis's only "
       "EFAST figure is Table 4.3, another build (MiniZed XC7Z007S, DAVIS240, one polarity, 32-bit "
       "timestamps: 6046 LUT, 3038 FF, 57 BRAM18K), and §6.4.2 says SFAST needs fewer resources than EFAST "
       "without a figure for the DAVIS346Zynq build; only its timestamp surface's BRAM18K is estimated",
       true}};
  return parts;
}

nlohmann::json unmodelled_json(bool with_alternatives) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& p : unmodelled_parts())
    if (with_alternatives || !p.alternative) j.push_back({{"part", p.part}, {"note", p.note}});
  return j;
}

ResourceTable estimate_resources(const DesignConfig& cfg, const Calibration& cal) {
  ResourceTable t;
  // AER: the DAVIS controller is fixed VHDL logic: LUT/FF as Table 6.5
  // reports them (not a prediction). Its BRAMs are its memories, mapped by
  // the same rule (aer_memories).
  Resources aer{2147, 4845, 0, 0};
  for (const auto& m : aer_memories(cfg)) aer.bram18k += m.bram18k;
  t.rows.push_back({"aer", aer});

  auto s = sfast_parts(cfg);
  for (auto* r : {&s.rw_sae, &s.ranker, &s.detector, &s.condition2, &s.pre_process, &s.control})
    scale(*r, cal.lut_sfast, cal.ff_sfast);
  t.rows.push_back({"sfast", sum({s.rw_sae, s.ranker, s.detector, s.condition2, s.pre_process, s.control})});
  auto a = abmof_parts(cfg);
  for (auto* r : {&a.rw_slices, &a.col_sad, &a.row_summer, &a.find_stream_min, &a.control})
    scale(*r, cal.lut_abmof, cal.ff_abmof);
  t.rows.push_back({"abmof", sum({a.rw_slices, a.col_sad, a.row_summer, a.find_stream_min, a.control})});
  t.rows.push_back({"sfast.rw_sae", s.rw_sae});
  t.rows.push_back({"sfast.streak_ranker", s.ranker});
  t.rows.push_back({"sfast.streak_detector", s.detector});
  t.rows.push_back({"sfast.final_corner_checking", s.condition2});
  t.rows.push_back({"sfast.pre_process_stream", s.pre_process});
  t.rows.push_back({"sfast.control", s.control});
  t.rows.push_back({"abmof.rw_slices", a.rw_slices});
  t.rows.push_back({"abmof.col_sad", a.col_sad});
  t.rows.push_back({"abmof.row_summer", a.row_summer});
  t.rows.push_back({"abmof.find_stream_min", a.find_stream_min});
  t.rows.push_back({"abmof.control", a.control});
  t.rows.push_back({"usb.fifo", Resources{0, 0, usb_fifo(cfg).bram18k, 0}});
  return t;
}

const Resources& ResourceTable::at(const std::string& module) const {
  for (auto& r : rows)
    if (r.module == module) return r.r;
  throw std::out_of_range("no resource row " + module);
}

Resources ResourceTable::total() const {
  Resources r;  // "usb.fifo" has a dot too: outside Table 6.5's total
  for (auto& row : rows)
    if (row.module.find('.') == std::string::npos) r += row.r;
  return r;
}

nlohmann::json ResourceTable::to_json() const {
  nlohmann::json j = nlohmann::json::object();
  for (auto& row : rows)
    j[row.module] = {{"lut", row.r.lut}, {"ff", row.r.ff}, {"bram18k", row.r.bram18k}, {"dsp", row.r.dsp}};
  return j;
}

}  // namespace edflow::power
