// The PL's AXI4-Lite bus for a test without the camera: the interconnect
// and the six register files on the given register sets, mapped at their
// addresses with the PS configuration's cycles, as the platform top maps
// its own (platforms/davis346zynq/davis346zynq_bus.cpp). A PsSubsystem
// binds its master port to `interconnect`.
#pragma once
#include <initializer_list>

#include "models/bus/axi_lite_interconnect.h"
#include "models/pe/edflow_registers.h"
#include "platforms/davis346zynq/edflow/abmof_register_file.h"
#include "platforms/davis346zynq/edflow/sfast_register_file.h"
#include "platforms/davis346zynq/pl/event_mux_register_file.h"
#include "platforms/davis346zynq/pl/events_generator_register_file.h"
#include "platforms/davis346zynq/pl/stream_duplicate_register_file.h"
#include "platforms/davis346zynq/pl/stream_switch_register_file.h"
#include "platforms/davis346zynq/ps/ps_config.h"

namespace edflow::test {

struct PlBus {
  PlBus(const davis::PsConfig& cfg, const sim::ClockDomain& clk, pe::SfastRegisters& sfast,
        pe::AbmofRegisters& abmof, davis::PlControlRegisters& pl)
      : interconnect("axi_interconnect", clk, static_cast<uint32_t>(cfg.interconnect_cycles.get())),
        sfast_regs("sfast_regs", sfast, clk),
        abmof_regs("abmof_regs", abmof, clk),
        event_mux_regs("event_mux_regs", pl, clk),
        stream_switch_regs("stream_switch_regs", pl, clk),
        stream_duplicate_regs("stream_duplicate_regs", pl, clk),
        events_generator_regs("events_generator_regs", pl, clk) {
    for (bus::RegisterFile* rf : std::initializer_list<bus::RegisterFile*>{
             &sfast_regs, &abmof_regs, &event_mux_regs, &stream_switch_regs, &stream_duplicate_regs,
             &events_generator_regs}) {
      rf->set_access_cycles(static_cast<uint32_t>(cfg.slave_cycles.get()));
      interconnect.map(*rf);
    }
  }

  bus::AxiLiteInterconnect interconnect;
  davis::SfastRegisterFile sfast_regs;
  davis::AbmofRegisterFile abmof_regs;
  davis::EventMuxRegisterFile event_mux_regs;
  davis::StreamSwitchRegisterFile stream_switch_regs;
  davis::StreamDuplicateRegisterFile stream_duplicate_regs;
  davis::EventsGeneratorRegisterFile events_generator_regs;
};

}  // namespace edflow::test
