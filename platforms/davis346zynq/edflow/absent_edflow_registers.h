// The EDFLOW IPs' AXI4-Lite slaves in a camera built without the IPs
// (edflow.enabled = false): the firmware still finds SFAST's and ABMOF's
// registers at their addresses and reads their reset values; nothing in
// the PL reads their configuration or publishes their status. Made from
// the same descriptions as the IPs' own (reset values follow the
// configuration), as children of the module being built (top.sfast_regs,
// top.abmof_regs).
#pragma once
#include "models/pe/edflow_registers.h"
#include "platforms/davis346zynq/camera_config.h"
#include "platforms/davis346zynq/edflow/abmof_register_desc.h"
#include "platforms/davis346zynq/edflow/abmof_register_file.h"
#include "platforms/davis346zynq/edflow/sfast_register_desc.h"
#include "platforms/davis346zynq/edflow/sfast_register_file.h"

namespace edflow::davis {

struct AbsentEdflowRegisters {
  AbsentEdflowRegisters(const EdflowConfig& cfg, const sim::ClockDomain& clk)
      : sfast_desc(sfast_block(cfg.sfast_ip())),
        abmof_desc(abmof_block(cfg.abmof)),
        sfast(sfast_desc),
        abmof(abmof_desc),
        sfast_file("sfast_regs", sfast, clk),
        abmof_file("abmof_regs", abmof, clk) {}

  bus::BlockSpec sfast_desc;
  bus::BlockSpec abmof_desc;
  pe::SfastRegisters sfast;
  pe::AbmofRegisters abmof;
  SfastRegisterFile sfast_file;
  AbmofRegisterFile abmof_file;
};

}  // namespace edflow::davis
