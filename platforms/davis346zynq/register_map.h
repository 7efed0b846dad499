// The AXI4-Lite register map of the virtual DAVIS346Zynq: one table per
// PL block, the single description from which the register files are
// built, docs/register_map.md is written and the firmware's C header
// firmware/edflow_regs.h is generated (a test checks both files against
// these tables, so none can drift).
//
// Sources: the address segments of the Vivado block design and the
// Vivado HLS generated driver headers of each IP (SensorsINI/EDFLOW,
// EDFLOW_Vivado_prj; DESIGN.md "Registers"). Where those give only a
// register's existence, not the meaning of its bits, the description
// says "assumption".
#pragma once
#include <string>
#include <vector>

#include "models/bus/register_spec.h"

namespace edflow::davis {

const bus::BlockSpec& sfast_block();             // SFAST_process_data, 0x43C50000
const bus::BlockSpec& abmof_block();             // EVABMOFStreamWithControl, 0x43C60000
const bus::BlockSpec& event_mux_block();         // EVMUXDataToXYTSStream, 0x43C30000
const bus::BlockSpec& stream_switch_block();     // eventStreamSwitch, 0x43C20000
const bus::BlockSpec& stream_duplicate_block();  // eventStreamDuplicate, 0x43C40000
const bus::BlockSpec& events_generator_block();  // eventsGeneratorViaFile, 0x43C10000

// Every block, in address order.
std::vector<const bus::BlockSpec*> register_map();

// Values of the registers whose bit meanings are this project's choice
// (marked "assumption" in the tables).
inline constexpr uint32_t kSwitchLive = 0;      // stream switch: input 0, the DVS
inline constexpr uint32_t kSwitchPlayback = 1;  // input 1, events from file
inline constexpr uint32_t kDisplayJaer = 0;     // stream duplicate: USB only
inline constexpr uint32_t kDisplayVga = 1;      // VGA only
inline constexpr uint32_t kDisplayMixed = 2;    // both

// The generated texts (docs/register_map.md, firmware/edflow_regs.h).
std::string register_map_markdown();
std::string register_map_c_header();

}  // namespace edflow::davis
