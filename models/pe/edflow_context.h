// What the EDFLOW PEs share: the functional state of each IP (plain C++
// from reference/, each PE touching only its own part of it, so timing
// cannot change the function), the findings log, the timing parameters
// and the registers.
#pragma once
#include "models/bus/dvs_event.h"
#include "models/pe/abmof_cost.h"
#include "models/pe/edflow_registers.h"
#include "models/pe/edflow_token.h"
#include "models/pe/edflow_timing.h"
#include "reference/abmof_as_built.h"
#include "reference/efast.h"
#include "reference/finding_log.h"
#include "reference/sfast_as_built.h"

namespace edflow::pe {

struct EdflowContext {
  ref::SfastAsBuilt& sfast;
  ref::AbmofAsBuilt& abmof;
  ref::FindingLog& log;
  const SfastTiming& sfast_timing;
  const AbmofTiming& abmof_timing;
  const ref::AbmofConfig& abmof_config;
  SfastRegisters& sfast_regs;
  AbmofRegisters& abmof_regs;
  const SliceMemoryTiming& memory;
  // The EFAST corner detector, when it replaces SFAST (else null).
  ref::Efast* efast;
  const EfastTiming& efast_timing;
  // The matched events' pixel patches, by handle (RWSlices -> ColSad).
  PatchPool& patches;

  // Quirks found by the next call belong to this event.
  void at(const bus::DvsEvent& e) { log.set_event(static_cast<int64_t>(e.index), e.ev.t_us); }
  int block(int scale) const {
    return abmof_config.match.block[scale];
  }
  int npc(int scale) const {
    return abmof_config.match.npc[scale];
  }
  // (2r+1) ceil(b / NPC): ColSad / RowSummer iterations (§6.4.4).
  uint64_t sad_iterations(int scale) const {
    return cost::sad_iterations(abmof_timing.radius, block(scale), npc(scale));
  }
};

}  // namespace edflow::pe
