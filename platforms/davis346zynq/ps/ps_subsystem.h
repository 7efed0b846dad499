// The PS side of the virtual DAVIS346Zynq behind one module: the PS with
// its console firmware, the console UART, the AXI4-Lite interconnect and
// the register files of every PL block (register_map.h), joined to the
// register sets the timed PL models use. The platform top constructs it
// only when a console or a script is asked for; without it the PL runs on
// its reset configuration, as before.
#pragma once
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/bus/axi_lite_interconnect.h"
#include "models/pe/edflow_registers.h"
#include "platforms/davis346zynq/edflow/abmof_register_file.h"
#include "platforms/davis346zynq/pl/event_mux_register_file.h"
#include "platforms/davis346zynq/pl/events_generator_register_file.h"
#include "platforms/davis346zynq/edflow/sfast_register_file.h"
#include "platforms/davis346zynq/pl/stream_duplicate_register_file.h"
#include "platforms/davis346zynq/pl/stream_switch_register_file.h"
#include "platforms/davis346zynq/ps/ps_config.h"
#include "platforms/davis346zynq/ps/ps_console_script.h"
#include "platforms/davis346zynq/ps/ps_processor.h"
#include "platforms/davis346zynq/ps/ps_uart.h"

namespace edflow::davis {

class PsSubsystem : public sc_core::sc_module {
 public:
  // pl_clk: the clock of the interconnect and the slaves (the PL clock).
  // console_echo: where the console's output goes live (nullptr: kept only).
  PsSubsystem(const sc_core::sc_module_name& name, const PsConfig& cfg,
              const sim::ClockDomain& pl_clk, pe::SfastRegisters& sfast, pe::AbmofRegisters& abmof,
              PlControlRegisters& pl, std::ostream* console_echo);

  // Keystrokes at simulated times (deterministic).
  void add_script(const std::vector<ScriptEntry>& entries);
  // Keys from a terminal; simulated time is paced to the wall clock.
  void attach_terminal(int fd);

  PsProcessor& ps() { return ps_; }
  PsUart& uart() { return uart_; }
  bus::AxiLiteInterconnect& interconnect() { return xbar_; }
  StreamSwitchRegisterFile& stream_switch() { return stream_switch_rf_; }
  const SfastRegisterFile& sfast_regs() const { return sfast_rf_; }
  const AbmofRegisterFile& abmof_regs() const { return abmof_rf_; }
  const EventsGeneratorRegisterFile& events_generator() const { return events_generator_rf_; }
  // Console transcript, script progress, bus statistics, for the report.
  nlohmann::json report() const;

 private:
  PsUart uart_;
  bus::AxiLiteInterconnect xbar_;
  SfastRegisterFile sfast_rf_;
  AbmofRegisterFile abmof_rf_;
  EventMuxRegisterFile event_mux_rf_;
  StreamSwitchRegisterFile stream_switch_rf_;
  StreamDuplicateRegisterFile stream_duplicate_rf_;
  EventsGeneratorRegisterFile events_generator_rf_;
  PsProcessor ps_;
  std::vector<ScriptEntry> script_;
};

}  // namespace edflow::davis
