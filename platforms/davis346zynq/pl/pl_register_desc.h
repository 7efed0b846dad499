// The register descriptions of the PL blocks around the EDFLOW IP, one
// table each (pl_register_desc.cpp), from which their register files, the
// firmware header and the docs are made.
#pragma once
#include <cstdint>

#include "models/bus/register_spec.h"

namespace edflow::davis {

const bus::BlockSpec& event_mux_block();         // EVMUXDataToXYTSStream, 0x43C30000
const bus::BlockSpec& stream_switch_block();     // eventStreamSwitch, 0x43C20000
const bus::BlockSpec& stream_duplicate_block();  // eventStreamDuplicate, 0x43C40000
const bus::BlockSpec& events_generator_block();  // eventsGeneratorViaFile, 0x43C10000

// Values of the registers whose bit meanings are this project's choice
// (marked "assumption" in the tables).
inline constexpr uint32_t kSwitchLive = 0;      // stream switch: input 0, the DVS
inline constexpr uint32_t kSwitchPlayback = 1;  // input 1, events from file
inline constexpr uint32_t kDisplayJaer = 0;     // stream duplicate: USB only
inline constexpr uint32_t kDisplayVga = 1;      // VGA only
inline constexpr uint32_t kDisplayMixed = 2;    // both

}  // namespace edflow::davis
