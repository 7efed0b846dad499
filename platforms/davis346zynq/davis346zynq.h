// The virtual DAVIS346Zynq camera (thesis chapter 5, Fig. 5.1/5.3, and the
// EDFLOW IPs of Fig. 6.2): sensor replay -> AER -> DVS state machine -> DVS
// FIFO -> multiplexer -> [SFAST -> ABMOF] -> output packer -> USB FIFO ->
// USB bulk link -> host. The PL's AXI4-Lite bus is the top's too: the
// interconnect (top.axi_interconnect) maps every IP's register file, each a
// child of its block, so the register path exists with or without a PS.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/finding.h"
#include "io/event_stream.h"
#include "models/bus/axi_lite_interconnect.h"
#include "models/bus/usb_bulk_link.h"
#include "platforms/davis346zynq/edflow/absent_edflow_registers.h"
#include "platforms/davis346zynq/pl/davis_controller.h"
#include "platforms/davis346zynq/edflow/edflow_ip.h"
#include "platforms/davis346zynq/pl/events_generator.h"
#include "platforms/davis346zynq/pl/events_generator_register_file.h"
#include "platforms/davis346zynq/pl/stream_duplicate_register_file.h"
#include "platforms/davis346zynq/host/host_sink.h"
#include "platforms/davis346zynq/pl/output_packer.h"
#include "platforms/davis346zynq/pl/pl_registers.h"
#include "sim/stall_injection.h"
#include "platforms/davis346zynq/camera_config.h"
#include "platforms/davis346zynq/sensor/sensor_replay.h"
#include "sim/report.h"

namespace edflow::davis {

// The ULPI clock the USB link runs on (60 MHz).
inline constexpr double kUlpiMhz = 60.0;

class Davis346Zynq : public sc_core::sc_module {
 public:
  Davis346Zynq(const sc_core::sc_module_name& name, const PlatformConfig& cfg,
               io::EventReader& input, std::unique_ptr<io::EventWriter> host_output,
               sim::Progress* progress, DvsStateMachine::FullCheck dvs_full_check);

  std::vector<sim::Drop> drops() const;
  std::vector<Finding> findings() const;
  SensorReplay& sensor() { return sensor_; }
  HostSink& host() { return host_; }
  OutputPacker& packer() { return packer_; }
  EdflowIp* edflow() { return edflow_ ? &*edflow_ : nullptr; }
  MultiplexerStateMachine& multiplexer() { return controller_.multiplexer(); }
  DavisController& davis_controller() { return controller_; }  // the work trace's front end
  const PlatformConfig& config() const { return cfg_; }
  // The registers of the PL blocks around the IPs (play and display mode...).
  PlControlRegisters& pl_registers() { return pl_regs_; }

  // The AXI4-Lite bus: a master (the PS, a test) binds its initiator
  // socket to the interconnect's `in` before elaboration ends.
  bus::AxiLiteInterconnect& interconnect() { return axi_interconnect_; }
  // The EDFLOW IPs' register sets and slaves: the IP's, or without the IPs
  // stand-ins nothing in the PL uses (absent_edflow_registers.h).
  pe::SfastRegisters& sfast_registers();
  pe::AbmofRegisters& abmof_registers();
  SfastRegisterFile& sfast_register_file();
  AbmofRegisterFile& abmof_register_file();
  StreamSwitchRegisterFile& stream_switch_register_file() { return controller_.stream_switch_regs(); }
  EventsGeneratorRegisterFile& events_generator_register_file() { return events_generator_regs_; }

  // SD-card playback (thesis A.5): adds eventsGeneratorViaFile, fed by the
  // PS whose clock is `ps`, as input 1 of the stream switch. Before the run.
  void enable_playback(sim::LocalClock& ps);
  // The PS will push no more events: the generator's input is closed at t.
  void end_playback(sim::Tick t);
  bool playback_enabled() const { return generator_ != nullptr; }
  EventsGeneratorViaFile* generator() { return generator_.get(); }

 private:
  void on_finding(const Finding& f);
  pe::TokenFifo& packer_input();
  // The slaves of the bus, in the order they are mapped.
  std::vector<bus::RegisterFile*> register_files();
  // Every block of the register map in the interconnect, at its address.
  void map_register_files();
  // A bus with a master: SFAST's status is read over it. Without one its
  // counters (all 0) stay out of the report, which is then as before the
  // bus belonged to the PL.
  void end_of_elaboration() override;

  const PlatformConfig& cfg_;
  sim::ClockDomain clk_;
  sim::ClockDomain ulpi_clk_{kUlpiMhz};
  std::vector<Finding> findings_;
  // Every event's record from the multiplexer to the output packer; the
  // streams in between carry its handle (models/pe/token_pool.h).
  pe::TokenPool tokens_;
  sim::TimedFifo<bus::DvsEvent> aer_requests_;
  std::optional<EdflowIp> edflow_;
  std::optional<pe::TokenFifo> bypass_;  // without EDFLOW
  // Before the controller, whose register files write and read it.
  PlControlRegisters pl_regs_;
  sim::TimedFifo<bus::UsbWord> usb_fifo_;
  HostSink host_;
  SensorReplay sensor_;
  DavisController controller_;
  OutputPacker packer_;
  bus::UsbBulkLink usb_;
  bus::AxiLiteInterconnect axi_interconnect_;
  // eventStreamDuplicate (a tap on the packer's output here, vga_output.h)
  // and eventsGeneratorViaFile (built only with playback) have no module of
  // their own that is always there: their slaves are the top's children.
  StreamDuplicateRegisterFile stream_duplicate_regs_;
  EventsGeneratorRegisterFile events_generator_regs_;
  std::optional<AbsentEdflowRegisters> absent_edflow_regs_;
  // Playback path, built by enable_playback only (a live run has none).
  std::unique_ptr<sim::TimedFifo<GeneratorInput>> generator_input_;
  std::unique_ptr<sim::TimedFifo<PlaybackItem>> playback_fifo_;
  std::unique_ptr<EventsGeneratorViaFile> generator_;
  std::vector<std::unique_ptr<sim::StallInjector>> stalls_;  // stall.*: the stages' injectors
};

}  // namespace edflow::davis
