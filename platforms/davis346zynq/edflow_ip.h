// The EDFLOW hardware (thesis Fig. 6.2): SFAST then ABMOF, every PE a
// timed module, every stream a time-stamped FIFO with the depth of the
// as-built HLS streams. SFAST (§6.4.2): preProcessStream -> rwSAE ->
// StreakRanker -> StreakDetector -> finalCornerChecking -> combine.
// ABMOF (§6.4.3, Fig. 6.12): DVSInterface -> SliceRotator -> per scale,
// coarse (2) to fine (0): RWSlices [-> reOrderStream] -> ColSad ->
// RowSummer -> FindStreamMin [-> getInitOffset] -> DensityCheckAndFeedback.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/pe/edflow_context.h"
#include "models/pe/edflow_token.h"
#include "reference/finding_log.h"
#include "sim/pe.h"

namespace edflow::pe {
class DvsInterface;
}

namespace edflow::davis {

struct EdflowConfig {
  ref::SfastConfig sfast;
  ref::AbmofConfig abmof;
  pe::SfastTiming sfast_timing;
  pe::AbmofTiming abmof_timing;
  pe::SliceMemoryTiming memory;
  pe::EdflowFifoDepths fifo;

  template <class F>
  void visit(F&& f) const {
    sfast.visit(f);
    abmof.visit(f);
    sfast_timing.visit(f);
    abmof_timing.visit(f);
    memory.visit(f);
    fifo.visit(f);
  }
  // The thesis's variant of the algorithm and its timing formulas.
  static EdflowConfig thesis();
};

class EdflowIp : public sc_core::sc_module {
 public:
  EdflowIp(const sc_core::sc_module_name& name, const EdflowConfig& cfg,
           const sim::ClockDomain& clk, FindingSink findings);
  ~EdflowIp() override;

  sim::TimedFifo<pe::EdflowToken>& input() { return *input_; }
  sim::TimedFifo<pe::EdflowToken>& output() { return *output_; }
  sim::Pe& first() { return *first_; }
  sim::Pe& last() { return *last_; }
  pe::SfastRegisters& sfast_registers() { return sfast_regs_; }
  pe::AbmofRegisters& abmof_registers() { return abmof_regs_; }
  const ref::FindingLog& finding_log() const { return log_; }
  uint64_t skipped() const;
  nlohmann::json status_json() const;

 private:
  template <class T>
  sim::TimedFifo<T>& fifo(const std::string& name, int depth);
  template <class P, class In, class Out, class... Args>
  P& add(const char* name, sim::TimedFifo<In>& in, sim::TimedFifo<Out>& out, Args&&... args);
  void build_sfast();
  void build_abmof();

  const EdflowConfig& cfg_;
  const sim::ClockDomain& clk_;
  ref::FindingLog log_;
  ref::SfastAsBuilt sfast_;
  ref::AbmofAsBuilt abmof_;
  pe::SfastRegisters sfast_regs_;
  pe::AbmofRegisters abmof_regs_;
  pe::EdflowContext ctx_;
  std::vector<std::unique_ptr<sim::FifoBase>> fifos_;
  std::vector<std::unique_ptr<sim::Pe>> pes_;
  sim::TimedFifo<pe::EdflowToken>* input_ = nullptr;
  sim::TimedFifo<pe::EdflowToken>* output_ = nullptr;
  sim::Pe* first_ = nullptr;
  sim::Pe* last_ = nullptr;
  pe::DvsInterface* dvs_interface_ = nullptr;
};

}  // namespace edflow::davis
