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
#include "platforms/davis346zynq/dvs_state_machine.h"
#include "platforms/davis346zynq/edflow_ip.h"
#include "platforms/davis346zynq/host_sink.h"
#include "platforms/davis346zynq/multiplexer_state_machine.h"
#include "platforms/davis346zynq/output_packer.h"
#include "platforms/davis346zynq/platform_config.h"
#include "platforms/davis346zynq/sensor_replay.h"
#include "sim/report.h"

namespace edflow::davis {

struct PlatformConfig {
  KernelConfig kernel;
  AerConfig aer;
  UsbConfig usb;
  Param<bool> edflow_enabled{true, "edflow.enabled", "the EDFLOW IPs (SFAST + ABMOF) are in the path",
                             false, true};
  EdflowConfig edflow;

  template <class F>
  void visit(F&& f) const {
    kernel.visit(f);
    aer.visit(f);
    usb.visit(f);
    f(edflow_enabled);
    edflow.visit(f);
  }
  // Rules across parameters; throws std::invalid_argument naming them.
  void validate() const;
};

class Davis346Zynq : public sc_core::sc_module {
 public:
  Davis346Zynq(const sc_core::sc_module_name& name, const PlatformConfig& cfg,
               io::EventReader& input, std::unique_ptr<io::EventWriter> host_output,
               sim::Progress* progress);

  std::vector<sim::Drop> drops() const;
  std::vector<Finding> findings() const;
  SensorReplay& sensor() { return sensor_; }
  HostSink& host() { return host_; }
  OutputPacker& packer() { return packer_; }
  EdflowIp* edflow() { return edflow_ ? &*edflow_ : nullptr; }

 private:
  void on_finding(const Finding& f);
  sim::TimedFifo<pe::EdflowToken>& packer_input();

  const PlatformConfig& cfg_;
  sim::ClockDomain clk_;
  sim::ClockDomain ulpi_clk_{60.0};
  std::vector<Finding> findings_;
  sim::TimedFifo<DvsEvent> aer_requests_;
  sim::TimedFifo<DvsEvent> dvs_fifo_;
  std::optional<EdflowIp> edflow_;
  std::optional<sim::TimedFifo<pe::EdflowToken>> bypass_;  // without EDFLOW
  sim::TimedFifo<bus::UsbWord> usb_fifo_;
  HostSink host_;
  SensorReplay sensor_;
  DvsStateMachine dvs_sm_;
  MultiplexerStateMachine mux_;
  OutputPacker packer_;
  bus::UsbBulkLink usb_;
};

}  // namespace edflow::davis
