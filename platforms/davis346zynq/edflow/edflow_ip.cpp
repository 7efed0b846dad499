#include "platforms/davis346zynq/edflow/edflow_ip.h"

#include "platforms/davis346zynq/edflow/abmof_register_desc.h"
#include "platforms/davis346zynq/edflow/described_status.h"
#include "platforms/davis346zynq/edflow/sfast_register_desc.h"

#include "models/pe/col_sad.h"
#include "models/pe/density_check_and_feedback.h"
#include "models/pe/dvs_interface.h"
#include "models/pe/efast_check_idx.h"
#include "models/pe/efast_output_combine.h"
#include "models/pe/efast_rw_sae.h"
#include "models/pe/efast_sorted_idx.h"
#include "models/pe/final_corner_checking.h"
#include "models/pe/find_stream_min.h"
#include "models/pe/get_init_offset.h"
#include "models/pe/reorder_stream.h"
#include "models/pe/row_summer.h"
#include "models/pe/rw_slices.h"
#include "models/pe/sfast_output_combine.h"
#include "models/pe/sfast_pre_process_stream.h"
#include "models/pe/sfast_rw_sae.h"
#include "models/pe/slice_rotator.h"
#include "models/pe/stage_chain.h"
#include "models/pe/streak_detector.h"
#include "models/pe/streak_ranker.h"
#include "platforms/davis346zynq/pe_roles.h"

namespace edflow::davis {

namespace {

// The power modules of the IP's streams (sim/power_decl.h). The x/y/ts/pol
// FIFOs into the IPs are the AER block's, as their BRAMs are (power/resources.cpp,
// aer_memories); SFAST's output is ABMOF's packet stream.
constexpr const char* kAerPower = "aer";
constexpr const char* kSfastStreams = "sfast.streams";
constexpr const char* kEfastStreams = "efast.streams";
constexpr const char* kAbmofStreams = "abmof.streams";

}  // namespace

EdflowIp::EdflowIp(const sc_core::sc_module_name& name, const EdflowConfig& cfg,
                   const sim::ClockDomain& clk, FindingSink findings, bool fuse_stages)
    : sc_module(name),
      cfg_(cfg),
      clk_(clk),
      log_(std::move(findings)),
      sfast_(cfg.sfast_ip(), &log_),
      abmof_(cfg.abmof, &log_),
      sfast_desc_(sfast_block(cfg.sfast_ip())),
      abmof_desc_(abmof_block(cfg.abmof)),
      sfast_regs_(sfast_desc_),
      abmof_regs_(abmof_desc_),
      efast_(cfg.efast() ? std::make_unique<ref::Efast>(cfg.efast_config()) : nullptr),
      ctx_{sfast_,       abmof_,      log_,        cfg.sfast_timing, cfg.abmof_timing,
           cfg.abmof,    sfast_regs_, abmof_regs_, cfg.memory,       efast_.get(),
           cfg.efast_timing, patches_},
      fuse_stages_(fuse_stages) {
  // The thesis's clear state machine, modelled in RwSlices, empties the
  // spare slices instead of the reference's own clearing.
  if (cfg.memory.slice_clear == pe::SliceClearMode::Background) abmof_.set_external_clear();
  input_ = &fifo<pe::TokenRef>("ip_input", cfg_.fifo.ip_input, kAerPower);
  build_abmof(cfg.efast() ? build_efast() : build_sfast());
}

EdflowIp::~EdflowIp() = default;

template <class T>
sim::TimedFifo<T>& EdflowIp::fifo(const std::string& n, int depth, const char* power) {
  auto f = std::make_unique<sim::TimedFifo<T>>(std::string(name()) + "." + n,
                                               static_cast<size_t>(depth), clk_.period(), clk_.period());
  f->declare_power(power);
  auto& ref = *f;
  fifos_.push_back(std::move(f));
  return ref;
}

template <class P, class In, class Out, class... Args>
P& EdflowIp::add(const char* n, sim::TimedFifo<In>& in, sim::TimedFifo<Out>& out, Args&&... args) {
  auto p = std::make_unique<P>(n, clk_, in, out, ctx_, std::forward<Args>(args)...);
  in.set_reader(p->local());
  out.set_writer(p->local());
  auto& ref = *p;
  chain_stages_.push_back(&ref);
  pes_.push_back(std::move(p));
  return ref;
}

void EdflowIp::end_chain(bool threads_when_status_read) {
  planned_.push_back({std::move(chain_stages_), threads_when_status_read});
  chain_stages_.clear();
}

void EdflowIp::end_of_elaboration() {
  if (!fuse_stages_) return;
  for (PlannedChain& p : planned_)
    if (!(p.threads_when_status_read && status_read_))
      chains_.push_back(std::make_unique<pe::StageChain>(std::move(p.stages)));
}

pe::TokenFifo& EdflowIp::build_sfast() {
  const int d = cfg_.fifo.sfast_stream;
  auto& f1 = fifo<pe::TokenRef>("sfast.pre_to_rw", d, kSfastStreams);
  auto& f2 = fifo<pe::TokenRef>("sfast.rw_to_rank", d, kSfastStreams);
  auto& f3 = fifo<pe::TokenRef>("sfast.rank_to_detect", d, kSfastStreams);
  auto& f4 = fifo<pe::TokenRef>("sfast.detect_to_check", d, kSfastStreams);
  auto& f5 = fifo<pe::TokenRef>("sfast.check_to_combine", d, kSfastStreams);
  auto& out = fifo<pe::TokenRef>("abmof_input", cfg_.fifo.abmof_input, kAbmofStreams);
  pe::StreakDetector* detector = nullptr;
  pe::SfastOutputCombine* combine = nullptr;
  block(pe_role::kSfast, [&] {
    first_ = &add<pe::SfastPreProcessStream>(pe_role::kCornerFirst, *input_, f1);
    add<pe::SfastRwSae>(pe_role::kRwSae, f1, f2);
    add<pe::StreakRanker>("streak_ranker", f2, f3);
    detector = &add<pe::StreakDetector>("streak_detector", f3, f4);
    add<pe::FinalCornerChecking>("final_corner_checking", f4, f5);
    combine = &add<pe::SfastOutputCombine>(pe_role::kCornerOutput, f5, out);
    sfast_rf_ = std::make_unique<SfastRegisterFile>("regs", sfast_regs_, clk_);
  });
  // Each status register has the PE that writes it, so the firmware's
  // reads see the value at their own simulated time.
  sfast_regs_.events_in.bind_writer(first_->local());
  sfast_regs_.area_threshold.bind_writer(first_->local());
  sfast_regs_.threshold.bind_writer(detector->local());
  sfast_regs_.events_out.bind_writer(combine->local());
  sfast_regs_.corners.bind_writer(combine->local());
  // One chain: only its head, preProcessStream, reads a register
  // (sfast.config). But when the bus reads SFAST's status, SFAST keeps one
  // thread per PE: the firmware polls sfast.events_in and sfast.corners (a
  // read at t waits until the writer's horizon passes t) while
  // DVSInterface, behind SFAST, waits for the firmware's horizon to read
  // abmof.config. When ABMOF lags, the events up to t only reach SFAST's
  // status registers if SFAST can hold them meanwhile: one thread per PE
  // gives each internal FIFO as room, a chain only its ends, and the
  // firmware run of tests/platform/fused_stages_test.cpp stalls.
  end_chain(/*threads_when_status_read=*/true);
  return out;
}

// The EFAST corner PEs in SFAST's place, on the same streams: the IP input
// FIFO in, ABMOF's packet stream out (depths as SFAST's internal streams).
pe::TokenFifo& EdflowIp::build_efast() {
  const int d = cfg_.fifo.sfast_stream;
  auto& f1 = fifo<pe::TokenRef>("efast.rw_to_rank", d, kEfastStreams);
  auto& f2 = fifo<pe::TokenRef>("efast.rank_to_check", d, kEfastStreams);
  auto& f3 = fifo<pe::TokenRef>("efast.check_to_combine", d, kEfastStreams);
  auto& out = fifo<pe::TokenRef>("abmof_input", cfg_.fifo.abmof_input, kAbmofStreams);
  block(pe_role::kEfast, [&] {
    first_ = &add<pe::EfastRwSae>(pe_role::kRwSae, *input_, f1);
    add<pe::EfastSortedIdx>("sorted_idx", f1, f2);
    add<pe::EfastCheckIdx>("check_idx", f2, f3);
    add<pe::EfastOutputCombine>(pe_role::kCornerOutput, f3, out);
    // SFAST's slave stays at its address (the firmware finds it); nothing
    // reads its configuration.
    sfast_rf_ = std::make_unique<SfastRegisterFile>("regs", sfast_regs_, clk_);
  });
  end_chain();  // no EFAST PE reads a register or its input's level
  return out;
}

void EdflowIp::build_abmof(pe::TokenFifo& in) {
  const int ev = cfg_.fifo.abmof_event, col = cfg_.fifo.abmof_column;
  auto& a1 = fifo<pe::TokenRef>("abmof.select", ev, kAbmofStreams);
  auto& a2 = fifo<pe::TokenRef>("abmof.rotated", ev, kAbmofStreams);
  output_ = &fifo<pe::TokenRef>("abmof_output", cfg_.fifo.output, kAbmofStreams);
  block(pe_role::kAbmof, [&] {
    // ABMOF is its own chain, headed by DVSInterface: it reads abmof.config
    // and, in the thesis variant, the level of SFAST's output FIFO, which
    // SFAST's chain must be free to fill ahead of it.
    dvs_interface_ = &add<pe::DvsInterface>(pe_role::kAbmofInput, in, a1);
    auto& rotator = add<pe::SliceRotator>("slice_rotator", a1, a2);
    abmof_regs_.delta_ts.bind_writer(rotator.local());
    abmof_regs_.area_threshold.bind_writer(rotator.local());
    pe::TokenFifo* next = &a2;
    // Only the scales that exist (abmof.scales): with n < 3 the chain starts
    // at scale n-1, whose initial offset is 0, and the PEs and FIFOs of the
    // coarser scales are not built.
    for (int s = abmof_.scales() - 1; s >= 0; --s) {
      const std::string sn = pe_role::scale_block(s);
      block(sn.c_str(), [&] { next = &build_abmof_scale(s, *next, ev, col); });
    }
    last_ = &add<pe::DensityCheckAndFeedback>(pe_role::kFlowOutput, *next, *output_);
    abmof_rf_ = std::make_unique<AbmofRegisterFile>("regs", abmof_regs_, clk_);
  });
  for (auto* r : {&abmof_regs_.vector_count, &abmof_regs_.radius_sum, &abmof_regs_.feedback_threshold,
                  &abmof_regs_.average_target})
    r->bind_writer(last_->local());
  end_chain();
}

// One scale of ABMOF (Fig. 6.12), coarse to fine: RWSlices [-> reOrderStream]
// -> ColSad -> RowSummer -> FindStreamMin [-> getInitOffset]. The
// reOrderStream and getInitOffset PEs belong to their scale as in the HLS
// (scales 1 and 0; scales above 0). Returns the scale's output stream.
pe::TokenFifo& EdflowIp::build_abmof_scale(int s, pe::TokenFifo& in, int ev, int col) {
  const std::string sc = "abmof.s" + std::to_string(s) + ".";
  auto& cols = fifo<pe::PatchToken>(sc + "columns", col, kAbmofStreams);
  add<pe::RwSlices>("rw_slices", in, cols, s);
  pe::PatchFifo* to_sad = &cols;
  if (s < 2 && cfg_.abmof_timing.reorder) {
    auto& re = fifo<pe::PatchToken>(sc + "reordered", col, kAbmofStreams);
    add<pe::ReorderStream>("reorder_stream", cols, re, s);
    to_sad = &re;
  }
  auto& sums = fifo<pe::TokenRef>(sc + "col_sums", ev, kAbmofStreams);
  auto& blocks = fifo<pe::TokenRef>(sc + "block_sads", ev, kAbmofStreams);
  auto& mins = fifo<pe::TokenRef>(sc + "of_ret", ev, kAbmofStreams);
  add<pe::ColSad>(pe_role::kColSad, *to_sad, sums, s);
  add<pe::RowSummer>("row_summer", sums, blocks, s);
  add<pe::FindStreamMin>("find_stream_min", blocks, mins, s);
  if (s == 0) return mins;
  auto& off = fifo<pe::TokenRef>(sc + "offset", ev, kAbmofStreams);
  add<pe::GetInitOffset>("get_init_offset", mins, off, s);
  return off;
}

void EdflowIp::block(const char* name, const std::function<void()>& build) {
  blocks_.push_back(std::make_unique<sim::Block>(name, [&](sim::Block&) { build(); }));
}

uint64_t EdflowIp::skipped() const { return dvs_interface_->skipped(); }
const char* EdflowIp::skip_place() const { return dvs_interface_->name(); }
const sim::FirstOccurrence& EdflowIp::first_skip() const { return dvs_interface_->first_skip(); }

nlohmann::json EdflowIp::status_json() const {
  return {{sfast_desc_.name, described_status(sfast_desc_, sfast_.status())},
          {abmof_desc_.name, described_status(abmof_desc_, abmof_.status())}};
}

nlohmann::json efast_sae_json(const memory::EfastSaeLayout& layout) {
  const auto sae = memory::efast_sae_array(layout);
  return {{"rams", sae.banks()},
          {"words_per_ram", sae.bank_depth()},
          {"word_bits", sae.word_bits()},
          {"bram18k", sae.bram18k()},
          {"utilisation", memory::efast_sae_utilisation(sae)}};
}

nlohmann::json EdflowIp::efast_json() const {
  if (!efast_) return nullptr;
  return {{"corners", efast_->corners()}, {"sae", efast_sae_json(cfg_.efast_sae)}};
}

}  // namespace edflow::davis
