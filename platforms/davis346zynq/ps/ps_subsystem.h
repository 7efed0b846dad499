// The PS side of the virtual DAVIS346Zynq behind one module: the PS with
// its console firmware and the console UART. Its M_AXI_GP0 initiator
// socket binds to the PL's AXI4-Lite interconnect (the platform top's,
// which maps every PL block's register file: davis346zynq.h), and its
// clock becomes the writer of the PL's configuration registers and the
// reader of their status registers. It is constructed only when a console
// or a script is asked for (ps_attach.h); without it the PL runs on its
// reset configuration and its bus has no master.
#pragma once
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/bus/axi_lite_interconnect.h"
#include "models/pe/edflow_registers.h"
#include "platforms/davis346zynq/pl/pl_registers.h"
#include "platforms/davis346zynq/ps/ps_config.h"
#include "platforms/davis346zynq/ps/ps_console_script.h"
#include "platforms/davis346zynq/ps/ps_processor.h"
#include "platforms/davis346zynq/ps/ps_uart.h"

namespace edflow::davis {

class PsSubsystem : public sc_core::sc_module {
 public:
  // pl_bus: the PL's interconnect; sfast, abmof, pl: the register sets
  // behind its slaves. console_echo: where the console's output goes live
  // (nullptr: kept only).
  PsSubsystem(const sc_core::sc_module_name& name, const PsConfig& cfg,
              bus::AxiLiteInterconnect& pl_bus, pe::SfastRegisters& sfast,
              pe::AbmofRegisters& abmof, PlControlRegisters& pl, std::ostream* console_echo);

  // Keystrokes at simulated times (deterministic).
  void add_script(const std::vector<ScriptEntry>& entries);
  // Keys from a terminal; simulated time is paced to the wall clock.
  void attach_terminal(int fd);

  PsProcessor& ps() { return ps_; }
  PsUart& uart() { return uart_; }
  // Console transcript, script progress, bus statistics, for the report.
  nlohmann::json report() const;

 private:
  PsUart uart_;
  PsProcessor ps_;
  std::vector<ScriptEntry> script_;
};

}  // namespace edflow::davis
