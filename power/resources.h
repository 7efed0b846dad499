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

// The design the estimate prices: plain values, made from the camera's
// parameter tree by design_from() (design_config.h), so `resources --set X`
// and `run --power --set X` price the same hardware.
struct DesignConfig {
  ref::BlockMatchConfig match;  // match.block, match.npc, match.valid_count_9bit
  memory::SliceMemoryConfig memory;  // slice RAMs: sensors, abmof.scales, memory.*
  int search_radius = 3;               // abmof.timing.radius
  int sfast_npc = 4;                   // sfast.timing.npc
  int sfast_ring = 12;                 // sfast.rings: 12 (outer only) or 20 (inner + outer)
  bool sad_in_dsp = true;              // abmof.sad_in_dsp
  int aer_fifo_width = 15;             // aer.dvs_fifo_width
  int ip_fifo_depth = 1024;            // edflow.fifo.ip_input
  int dvs_fifo_depth = 2048;           // aer.dvs_fifo_depth
  int usb_fifo_depth = 16384;          // usb.fifo_depth (16-bit words in)
  // The HLS streams between the PEs (stream_fifos.h), edflow.fifo.*.
  int sfast_stream_depth = 10, abmof_input_depth = 70, abmof_event_depth = 30, output_depth = 20;

  int block(int scale) const;  // 0 fine, 1 medium, 2.. coarse
  int npc(int scale) const;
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
  std::vector<ResourceRow> rows;  // IPs, each IP's PEs (module "ip.pe"), then "usb.fifo"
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
// The USB FIFO (usb.fifo_depth x 16 bits in): its BRAM18K by the same rule.
// It is the table's row "usb.fifo", outside total(): Table 6.5 does not
// count it (resources.cpp).
AerMemory usb_fifo(const DesignConfig& cfg);

// Parts of the hardware whose LUT/FF no public figure gives, so the
// estimate has no term of their own (resources.cpp says where we looked):
// reports list them rather than price them as a silent 0.
struct UnmodelledPart {
  const char* part;   // "abmof.reorder_stream", "efast"
  const char* note;   // what is missing and what the sources do say
  bool alternative;   // not in the as-built design (only with a --set that builds it)
};
const std::vector<UnmodelledPart>& unmodelled_parts();
// The parts as a report's JSON: [{"part", "note"}], the alternatives only if asked.
nlohmann::json unmodelled_json(bool with_alternatives);

// The raw (uncalibrated) LUT/FF formula totals, for fitting the factors.
Resources abmof_raw(const DesignConfig& cfg);
Resources sfast_raw(const DesignConfig& cfg);

}  // namespace edflow::power
