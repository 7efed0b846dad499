// The AXI4-Lite register map of the virtual DAVIS346Zynq: the register
// descriptions of every PL block, each living with its IP
// (edflow/sfast_register_desc.*, edflow/abmof_register_desc.*,
// pl/pl_register_desc.*). Each is the single description from which the
// block's register file and TimedRegisters are built, its status is
// reported, docs/register_map.md is written and the firmware's C header
// firmware/edflow_regs.h is generated (a test checks both files against
// the descriptions, so none can drift). The EDFLOW IPs' descriptions are
// built from the configuration: reset values follow their parameters;
// register_map() holds the as-built ones (every parameter at its default).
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
#include "platforms/davis346zynq/edflow/abmof_register_desc.h"
#include "platforms/davis346zynq/edflow/sfast_register_desc.h"
#include "platforms/davis346zynq/pl/pl_register_desc.h"

namespace edflow::davis {

// 0x00-0x0C of every HLS s_axilite slave are reserved (no ap_ctrl: the IPs
// run free with ap_start tied high in the block design).
// The HLS places a value's ap_vld right after the value's last word.
inline constexpr const char* kValidFlag =
    "valid flag of the value just before it: 1 after the IP updated it, cleared on read";

// Every block as built, in address order.
std::vector<const bus::BlockSpec*> register_map();

// The generated texts (docs/register_map.md, firmware/edflow_regs.h).
std::string register_map_markdown();
std::string register_map_c_header();

}  // namespace edflow::davis
