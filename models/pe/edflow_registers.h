// The AXI4-Lite registers of the SFAST and ABMOF IPs as the timed PEs see
// them (DESIGN.md "Registers"; offsets in the comments). Configuration
// registers are written by the firmware and read by the PEs at the event
// they apply to; status registers are written by the PEs when their value
// changes and read by the firmware. Both are TimedRegisters, so a write at
// simulated time t takes effect exactly from t on, whatever the kernel's
// interleaving. The register files that decode AXI4-Lite addresses onto
// these live with the bus models.
#pragma once
#include <cstdint>

#include "sim/timed_register.h"

namespace edflow::pe {

struct SfastRegisters {  // base 0x43C50000
  // 0x10: bit 0 every event a corner, bit 1 only corners pass, bit 2
  // threshold from bits 15:8, bit 3 area threshold from bits 23:8.
  sim::TimedRegister<uint32_t> config{"sfast.config", 0};
  sim::TimedRegister<uint32_t> events_in{"sfast.events_in", 0};        // 0x18
  sim::TimedRegister<uint32_t> events_out{"sfast.events_out", 0};      // 0x24 (counts 2 per event)
  sim::TimedRegister<uint64_t> corners{"sfast.corners", 0};            // 0x30 (64-bit)
  sim::TimedRegister<uint32_t> threshold{"sfast.threshold", 3};        // 0x3C
  sim::TimedRegister<uint32_t> area_threshold{"sfast.area_threshold", 700};  // 0x44
};

struct AbmofRegisters {  // base 0x43C60000
  // 0x10: bit 0 area threshold from bits 23:8, bit 1 average target from 23:8.
  sim::TimedRegister<uint32_t> config{"abmof.config", 0};
  sim::TimedRegister<uint32_t> delta_ts{"abmof.delta_ts", 0};                  // 0x18
  sim::TimedRegister<uint32_t> area_threshold{"abmof.area_threshold", 700};    // 0x20
  sim::TimedRegister<uint32_t> feedback_threshold{"abmof.feedback_threshold", 700};  // 0x28
  sim::TimedRegister<uint32_t> vector_count{"abmof.vector_count", 0};          // 0x30
  sim::TimedRegister<uint32_t> radius_sum{"abmof.radius_sum", 0};              // 0x38
  sim::TimedRegister<uint32_t> average_target{"abmof.average_target", 30};     // 0x40
};

}  // namespace edflow::pe
