// The virtual DAVIS346Zynq camera (thesis chapter 5, Fig. 5.1/5.3, and the
// EDFLOW IPs of Fig. 6.2): sensor replay -> AER -> DVS state machine -> DVS
// FIFO -> multiplexer -> [SFAST -> ABMOF] -> output packer -> USB FIFO ->
// USB bulk link -> host.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/finding.h"
#include "io/event_stream.h"
#include "models/bus/usb_bulk_link.h"
#include "platforms/davis346zynq/pl/davis_controller.h"
#include "platforms/davis346zynq/edflow/edflow_ip.h"
#include "platforms/davis346zynq/pl/events_generator.h"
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
  const PlatformConfig& config() const { return cfg_; }
  // The registers of the PL blocks around the IPs (play and display mode...).
  PlControlRegisters& pl_registers() { return pl_regs_; }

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
  sim::TimedFifo<bus::UsbWord> usb_fifo_;
  HostSink host_;
  SensorReplay sensor_;
  DavisController controller_;
  OutputPacker packer_;
  bus::UsbBulkLink usb_;
  PlControlRegisters pl_regs_;
  // Playback path, built by enable_playback only (a live run has none).
  std::unique_ptr<sim::TimedFifo<GeneratorInput>> generator_input_;
  std::unique_ptr<sim::TimedFifo<PlaybackItem>> playback_fifo_;
  std::unique_ptr<EventsGeneratorViaFile> generator_;
  std::vector<std::unique_ptr<sim::StallInjector>> stalls_;  // stall.*: the stages' injectors
};

}  // namespace edflow::davis
