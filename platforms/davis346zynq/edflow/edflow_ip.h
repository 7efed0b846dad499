// The EDFLOW hardware (thesis Fig. 6.2): SFAST then ABMOF, every PE a
// timed module, every stream a time-stamped FIFO with the depth of the
// as-built HLS streams. SFAST (§6.4.2): preProcessStream -> rwSAE ->
// StreakRanker -> StreakDetector -> finalCornerChecking -> combine.
// ABMOF (§6.4.3, Fig. 6.12): DVSInterface -> SliceRotator -> per scale,
// coarse (2, or abmof.scales - 1) to fine (0): RWSlices [-> reOrderStream]
// -> ColSad -> RowSummer -> FindStreamMin [-> getInitOffset] ->
// DensityCheckAndFeedback.
// With edflow.corner_detector = efast the EFAST corner PEs of chapter 4
// (rwSAE -> sortedIdx -> checkIdx -> combine) take SFAST's place.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/bus/register_spec.h"
#include "models/pe/edflow_context.h"
#include "platforms/davis346zynq/camera_config.h"
#include "models/memory/efast_sae_memory.h"
#include "models/pe/edflow_token.h"
#include "platforms/davis346zynq/edflow/abmof_register_file.h"
#include "platforms/davis346zynq/edflow/sfast_register_file.h"
#include "reference/efast.h"
#include "reference/finding_log.h"
#include "sim/block.h"
#include "sim/first_occurrence.h"
#include "sim/pe.h"

namespace edflow::pe {
class DvsInterface;
class StageBase;
class StageChain;
}

namespace edflow::davis {

// EFAST's timestamp surface for reports: RAMs, words, word bits, BRAM18K.
nlohmann::json efast_sae_json(const memory::EfastSaeLayout& layout);

class EdflowIp : public sc_core::sc_module {
 public:
  // fuse_stages: each stage chain on one thread (models/pe/stage_chain.h),
  // else one thread per PE.
  EdflowIp(const sc_core::sc_module_name& name, const EdflowConfig& cfg,
           const sim::ClockDomain& clk, FindingSink findings, bool fuse_stages);
  ~EdflowIp() override;

  pe::TokenFifo& input() { return *input_; }
  pe::TokenFifo& output() { return *output_; }
  sim::Pe& first() { return *first_; }
  sim::Pe& last() { return *last_; }
  pe::SfastRegisters& sfast_registers() { return sfast_regs_; }
  pe::AbmofRegisters& abmof_registers() { return abmof_regs_; }
  // The IPs' AXI4-Lite slaves (s_axi_config), children of their blocks:
  // top.edflow.sfast.regs (top.edflow.efast.regs with EFAST in SFAST's
  // place, at SFAST's address) and top.edflow.abmof.regs. The platform top
  // maps them into its interconnect.
  SfastRegisterFile& sfast_register_file() { return *sfast_rf_; }
  AbmofRegisterFile& abmof_register_file() { return *abmof_rf_; }
  const ref::FindingLog& finding_log() const { return log_; }
  // A process on the AXI4-Lite bus (the PS firmware, the host's EP0
  // requests through it) reads SFAST's status registers: SFAST then keeps
  // one thread per PE (edflow_ip.cpp). Before the simulation starts.
  void status_read_by_bus() { status_read_ = true; }
  uint64_t skipped() const;
  // Where ABMOF skips events (DVSInterface's half-full check).
  const char* skip_place() const;
  const sim::FirstOccurrence& first_skip() const;
  nlohmann::json status_json() const;
  // EFAST's corner count and timestamp-surface memory; null with SFAST.
  nlohmann::json efast_json() const;

 private:
  template <class T>
  // A stream of the IP, with the power module its writes and reads are.
  sim::TimedFifo<T>& fifo(const std::string& name, int depth, const char* power);
  template <class P, class In, class Out, class... Args>
  P& add(const char* name, sim::TimedFifo<In>& in, sim::TimedFifo<Out>& out, Args&&... args);
  // The corner detector from the IP input FIFO; returns its output stream,
  // ABMOF's packet stream.
  pe::TokenFifo& build_sfast();
  pe::TokenFifo& build_efast();
  void build_abmof(pe::TokenFifo& in);
  pe::TokenFifo& build_abmof_scale(int scale, pe::TokenFifo& in, int event_depth, int column_depth);
  // A block of Fig. 6.2 (SFAST, ABMOF, one ABMOF scale): the PEs `build`
  // adds become its children in the SystemC hierarchy (sim/block.h).
  void block(const char* name, const std::function<void()>& build);
  // The stages added since the last call become one chain (or stay one
  // thread each). A chain must start at each stage that asks a
  // time-dependent question: stage_chain.h.
  void end_chain(bool threads_when_status_read = false);
  // The chains are made once the platform is complete, when it is known
  // whether the bus reads SFAST's status.
  void end_of_elaboration() override;

  const EdflowConfig& cfg_;
  const sim::ClockDomain& clk_;
  ref::FindingLog log_;
  ref::SfastAsBuilt sfast_;
  ref::AbmofAsBuilt abmof_;
  // The IPs' register descriptions, built from cfg (reset values follow
  // their parameters); the TimedRegisters and register files are made from them.
  bus::BlockSpec sfast_desc_;
  bus::BlockSpec abmof_desc_;
  pe::SfastRegisters sfast_regs_;
  pe::AbmofRegisters abmof_regs_;
  std::unique_ptr<ref::Efast> efast_;  // only with edflow.corner_detector = efast
  pe::PatchPool patches_;
  pe::EdflowContext ctx_;
  std::vector<std::unique_ptr<sim::FifoBase>> fifos_;
  // Before pes_: a block outlives its PEs (SystemC children unlink from
  // their parent when destroyed). Children first within blocks_ too.
  std::vector<std::unique_ptr<sim::Block>> blocks_;
  std::vector<std::unique_ptr<sim::Pe>> pes_;
  // After blocks_ too (children of the blocks), and after the register
  // sets their hooks use.
  std::unique_ptr<SfastRegisterFile> sfast_rf_;
  std::unique_ptr<AbmofRegisterFile> abmof_rf_;
  bool fuse_stages_;
  std::vector<pe::StageBase*> chain_stages_;  // of the chain being built
  struct PlannedChain {
    std::vector<pe::StageBase*> stages;
    bool threads_when_status_read;  // one thread per PE if the bus reads the IP's status
  };
  std::vector<PlannedChain> planned_;
  bool status_read_ = false;
  std::vector<std::unique_ptr<pe::StageChain>> chains_;
  pe::TokenFifo* input_ = nullptr;
  pe::TokenFifo* output_ = nullptr;
  sim::Pe* first_ = nullptr;
  sim::Pe* last_ = nullptr;
  pe::DvsInterface* dvs_interface_ = nullptr;
};

}  // namespace edflow::davis
