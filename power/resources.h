// Resource estimate of the EDFLOW design from its parameters: BRAM18K from
// the memory mapping (models/memory), DSP48 from the SAD subtractors the
// HLS code binds to DSPs, LUT/FF per PE from first-principles LUT6 counts
// (resources.cpp documents every term) times one factor per IP fitted to
// Table 6.5 (kept in the profile). The AER block (the DAVIS controller) is
// fixed logic that no parameter here changes: its LUT/FF are Table 6.5's.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "models/memory/multiscale_slice_memory.h"
#include "power/profile.h"
#include "reference/abmof_as_built.h"

namespace edflow::power {

struct DesignConfig {
  ref::BlockMatchConfig match;           // match.block_fine/medium/coarse, match.npc_fine
  memory::SliceMemoryConfig memory;      // memory.sensor_width/height, abmof.scales, slices, ports
  Param<int> npc_medium{1, "resources.npc_medium", "ColSad columns per step at scale 1 (as built 1)",
                        1, 31};
  Param<int> npc_coarse{1, "resources.npc_coarse", "ColSad columns per step at scale 2 (as built 1)",
                        1, 31};
  Param<int> search_radius{3, "resources.search_radius", "r: search radius at every scale", 1, 7};
  Param<int> sfast_npc{4, "resources.sfast_npc",
                       "parallel StreakRanker/StreakDetector copies (§6.4.2: 4)", 1, 12};
  Param<int> sfast_ring{12, "resources.sfast_ring", "SFAST ring pixels checked (as built: outer, 12)",
                        8, 20};
  Param<bool> sad_in_dsp{true, "resources.sad_in_dsp",
                         "bind the |RB-TB| subtract to DSP48 (as built: AddSub_DSP)", false, true};
  Param<int> aer_fifo_width{15, "resources.aer_fifo_width",
                            "bits per word of the DAVIS DVS event FIFO (EVENT_WIDTH of the DAVIS "
                            "logic: 15)", 1, 72};
  Param<int> ip_fifo_depth{1024, "resources.ip_fifo_depth",
                           "depth of the x/y/ts/pol FIFOs into the IPs (as built 1024)", 16, 1 << 16};
  Param<int> dvs_fifo_depth{2048, "aer.dvs_fifo_depth", "DAVIS controller DVS event FIFO depth", 1,
                            1 << 22};

  int block(int scale) const;  // 0 fine, 1 medium, 2.. coarse
  int npc(int scale) const;
  template <class F>
  void visit(F&& f) const {
    match.visit(f);
    memory.visit(f);
    f(npc_medium), f(npc_coarse), f(search_radius), f(sfast_npc), f(sfast_ring), f(sad_in_dsp),
        f(aer_fifo_width), f(ip_fifo_depth), f(dvs_fifo_depth);
  }
};

struct Resources {
  double lut = 0, ff = 0;
  int64_t bram18k = 0, dsp = 0;
  Resources& operator+=(const Resources& o);
};

struct ResourceRow {
  std::string module;  // "aer", "sfast", "abmof", "abmof.rw_slices", ...
  Resources r;
};

struct ResourceTable {
  std::vector<ResourceRow> rows;  // IPs, then each IP's PEs (module "ip.pe")
  const Resources& at(const std::string& module) const;  // throws if absent
  Resources total() const;  // the IP rows (no dot in the name)
  nlohmann::json to_json() const;
};

ResourceTable estimate_resources(const DesignConfig& cfg, const Calibration& cal);

// The memories of the AER block (the DAVIS controller and the FIFOs that
// carry its events into the IPs), each mapped to BRAM18K by the rule of
// models/memory. resources.cpp names where each comes from.
struct AerMemory {
  std::string name;
  int depth = 0, width = 0;
  int64_t bram18k = 0;
};
std::vector<AerMemory> aer_memories(const DesignConfig& cfg);

// The raw (uncalibrated) LUT/FF formula totals, for fitting the factors.
Resources abmof_raw(const DesignConfig& cfg);
Resources sfast_raw(const DesignConfig& cfg);

}  // namespace edflow::power
