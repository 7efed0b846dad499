// The register description of the ABMOF IP (EVABMOFStreamWithControl,
// s_axi_config at 0x43C60000): the one table from which its register file,
// its TimedRegisters (pe::AbmofRegisters), its status in the report, the
// firmware's header and docs/register_map.md are made. Reset values of the
// status registers that show a parameter are that parameter's value.
#pragma once
#include "models/bus/register_spec.h"
#include "reference/abmof_as_built.h"

namespace edflow::davis {

bus::BlockSpec abmof_block(const ref::AbmofConfig& cfg);
// As built (the defaults of every parameter): the firmware header and docs.
const bus::BlockSpec& abmof_block();

}  // namespace edflow::davis
