// The register description of the SFAST IP (SFAST_process_data,
// s_axi_config at 0x43C50000): the one table from which its register file,
// its TimedRegisters (pe::SfastRegisters), its status in the report, the
// firmware's header and docs/register_map.md are made. Reset values of the
// status registers that show a parameter are that parameter's value.
#pragma once
#include "models/bus/register_spec.h"
#include "reference/sfast_as_built.h"

namespace edflow::davis {

// The description of an SFAST IP built with `cfg` (its rotation the one it
// shares with ABMOF: EdflowConfig::sfast_ip()).
bus::BlockSpec sfast_block(const ref::SfastConfig& cfg);
// As built (the defaults of every parameter): the firmware header and docs.
const bus::BlockSpec& sfast_block();

}  // namespace edflow::davis
